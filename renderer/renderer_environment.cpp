// renderer_environment.cpp: the Renderer's environment (Scene's environment): the
// panorama the asset cache holds, uploaded as a half-float texture with its mip chain
// (the highlight's blur by gloss, environment.glsl), and its spherical-harmonic
// coefficients, which use() hands to every program that reads them. Not here: making
// or reading panoramas (assets/environment.cpp) or which look has one (variants).
#include "renderer/renderer_parts.hpp"

namespace furlab {

void Renderer::bind_environment(const Look& params) {
    std::string error;
    const EnvironmentAsset* env = params.scene.environment == Environment::none ? nullptr
                                                                                  : assets_->environment(params, error);
    if (!env) return;
    if (!environment_ || environment_id_ != env->id) {
        if (!environment_) environment_ = gl::make_texture();
        glActiveTexture(GL_TEXTURE0 + kEnvironmentUnit);
        glBindTexture(GL_TEXTURE_2D, environment_.get());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        // Rows as the panorama has them, the zenith first: t 0 is up (environment.glsl).
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB16F, env->panorama.width, env->panorama.height, 0, GL_RGB, GL_FLOAT,
                     env->panorama.rgb.data());
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);  // round the horizon
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        environment_id_ = env->id;
        environment_sh_ = env->sh;
    }
    glActiveTexture(GL_TEXTURE0 + kEnvironmentUnit);
    glBindTexture(GL_TEXTURE_2D, environment_.get());
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace furlab
