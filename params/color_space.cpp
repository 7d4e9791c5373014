// color_space.cpp: sRGB transfer, the tone curve and the grade (see header). The
// GLSL twin is shaders/grade.glsl; tests compare the two.
#include "params/color_space.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace furlab {

float srgb_to_linear(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

glm::vec3 srgb_to_linear(const glm::vec3& c) { return {srgb_to_linear(c.x), srgb_to_linear(c.y), srgb_to_linear(c.z)}; }
glm::vec3 linear_to_srgb(const glm::vec3& c) { return {linear_to_srgb(c.x), linear_to_srgb(c.y), linear_to_srgb(c.z)}; }

glm::vec3 tonemapped(const glm::vec3& linear, Tonemap curve) {
    const glm::vec3 x = glm::max(linear, glm::vec3(0.0f));
    if (curve == Tonemap::none) return glm::min(x, glm::vec3(1.0f));
    const glm::vec3 s = 0.6f * x;
    return glm::clamp(s * (2.51f * s + 0.03f) / (s * (2.43f * s + 0.59f) + 0.14f), 0.0f, 1.0f);
}

glm::vec3 graded(const glm::vec3& linear, float exposure, Tonemap curve) {
    return linear_to_srgb(tonemapped(linear * std::exp2(exposure), curve));
}

glm::vec3 shading_color(const glm::vec3& srgb, const Look& p) {
    return p.view.lighting_space == LightingSpace::linear ? srgb_to_linear(srgb) : srgb;
}

}  // namespace furlab
