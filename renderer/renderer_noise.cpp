// renderer_noise.cpp: the Renderer's noise texture (the fur's displacement and
// frequency variation, fur.glsl): generated on the CPU (noise.cpp) when its size or
// seed changes and uploaded as 8-bit texels. Not the shader's own Perlin noise
// (noise_in_shader), which needs no texture.
#include "renderer/renderer_parts.hpp"

#include "geometry/noise.hpp"

#include <cmath>
#include <cstdint>

namespace furlab {

void Renderer::update_noise(const Look& params) {
    // The texture depends on its size and the seed only; the frequency enters through
    // the size rule, so a frequency drag regenerates it only when the size changes.
    int size = params.view.noise_size == 0 ? auto_noise_size(params.coats[0].frequency) : std::max(16, params.view.noise_size);
    if (noise_ && size == noise_size_ && params.view.noise_seed == noise_seed_) {
        // Bound again every frame: the unit is the context's, and whatever else drew in
        // it since (another Renderer, whose noise deleted unbinds it; the editor's UI)
        // may have left another texture, or none, there.
        glActiveTexture(GL_TEXTURE0 + kNoiseUnit);
        glBindTexture(GL_TEXTURE_2D, noise_.get());
        glActiveTexture(GL_TEXTURE0);
        return;
    }
    NoiseImage img = make_noise(size, static_cast<uint32_t>(params.view.noise_seed));
    if (!noise_) noise_ = gl::make_texture();
    glActiveTexture(GL_TEXTURE0 + kNoiseUnit);
    glBindTexture(GL_TEXTURE_2D, noise_.get());
    // 8 bits a channel, stored as (n + 1) / 2: llvmpipe filters unorm8 textures several
    // times faster than float ones, and the noise only needs to be smooth (filtering
    // interpolates between texels in more than 8 bits).
    std::vector<uint8_t> texels(static_cast<size_t>(img.size) * img.size * 4, 255);
    for (size_t i = 0, n = static_cast<size_t>(img.size) * img.size; i < n; ++i)
        for (size_t c = 0; c < 3; ++c)
            texels[4 * i + c] = static_cast<uint8_t>(std::lround(std::clamp(img.rgb[3 * i + c] * 0.5f + 0.5f, 0.0f, 1.0f) * 255.0f));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.size, img.size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glActiveTexture(GL_TEXTURE0);
    noise_size_ = img.size;
    noise_seed_ = params.view.noise_seed;
}

}  // namespace furlab
