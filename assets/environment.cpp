// environment.cpp: the generated panoramas and the spherical-harmonic projection
// (see header).
#include "assets/environment.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace furlab {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A soft-edged disc of `radius` radians about `axis`: 1 inside, 0 past radius*1.5.
float softbox(const glm::vec3& d, const glm::vec3& axis, float radius) {
    const float angle = std::acos(std::clamp(glm::dot(d, glm::normalize(axis)), -1.0f, 1.0f));
    return std::clamp((1.5f * radius - angle) / (0.5f * radius), 0.0f, 1.0f);
}

glm::vec3 studio(const glm::vec3& d) {
    // A grey room, darker below; a large warm soft box up, right and in front; a
    // cooler strip on the left; a faint floor bounce.
    glm::vec3 c = glm::mix(glm::vec3(0.05f), glm::vec3(0.22f), 0.5f + 0.5f * d.y);
    // The soft box gives about the key light's irradiance (1), the room a third of it.
    c += glm::vec3(3.0f, 2.8f, 2.6f) * softbox(d, {0.6f, 0.6f, 0.55f}, 0.35f);
    c += glm::vec3(1.0f, 1.15f, 1.35f) * softbox(d, {-0.9f, 0.1f, -0.2f}, 0.22f);
    return c;
}

glm::vec3 sky(const glm::vec3& d) {
    // About the key light's irradiance from the sky (radiance a third), more from the sun.
    if (d.y < 0.0f) return glm::mix(glm::vec3(0.12f, 0.1f, 0.08f), glm::vec3(0.05f, 0.04f, 0.03f), std::min(1.0f, -4.0f * d.y));
    const float up = std::pow(d.y, 0.4f);
    glm::vec3 c = glm::mix(glm::vec3(0.34f, 0.36f, 0.38f), glm::vec3(0.08f, 0.15f, 0.34f), up);
    c += glm::vec3(60.0f, 55.0f, 45.0f) * softbox(d, {0.5f, 0.6f, 0.3f}, 0.05f);  // the sun
    return c;
}

}  // namespace

glm::vec3 panorama_direction(int x, int y, int width, int height) {
    const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(width);
    const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
    const float phi = (u - 0.5f) * 2.0f * kPi, theta = v * kPi;  // phi 0 is -z
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

FloatImage generated_environment(Environment kind) {
    FloatImage img;
    img.width = 256;
    img.height = 128;
    img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const glm::vec3 d = panorama_direction(x, y, img.width, img.height);
            const glm::vec3 c = kind == Environment::sky ? sky(d) : studio(d);
            float* px = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
            px[0] = c.x;
            px[1] = c.y;
            px[2] = c.z;
        }
    return img;
}

namespace {
// Y_i(n) without their constants, in the header's order.
std::array<float, 9> basis(const glm::vec3& n) {
    return {1.0f, n.y, n.z, n.x, n.x * n.y, n.y * n.z, 3.0f * n.z * n.z - 1.0f, n.x * n.z, n.x * n.x - n.y * n.y};
}
// Each Y_i's constant squared (the projection's and the evaluation's), times the
// cosine lobe's band factor A_l over pi (1, 2/3, 1/4): irradiance over pi.
constexpr std::array<float, 9> kFold = {
    0.282095f * 0.282095f * 1.0f,      0.488603f * 0.488603f * 2.0f / 3.0f, 0.488603f * 0.488603f * 2.0f / 3.0f,
    0.488603f * 0.488603f * 2.0f / 3.0f, 1.092548f * 1.092548f * 0.25f,   1.092548f * 1.092548f * 0.25f,
    0.315392f * 0.315392f * 0.25f,     1.092548f * 1.092548f * 0.25f,     0.546274f * 0.546274f * 0.25f};
}  // namespace

std::array<glm::vec3, 9> irradiance_sh(const FloatImage& p) {
    std::array<glm::vec3, 9> sh{};
    if (p.width < 1 || p.height < 1) return sh;
    const float texel = (2.0f * kPi / static_cast<float>(p.width)) * (kPi / static_cast<float>(p.height));
    for (int y = 0; y < p.height; ++y) {
        const float theta = (static_cast<float>(y) + 0.5f) / static_cast<float>(p.height) * kPi;
        const float weight = texel * std::sin(theta);  // the texel's solid angle
        for (int x = 0; x < p.width; ++x) {
            const std::array<float, 9> b = basis(panorama_direction(x, y, p.width, p.height));
            const float* px = &p.rgb[(static_cast<size_t>(y) * p.width + x) * 3];
            const glm::vec3 light(px[0], px[1], px[2]);
            for (int i = 0; i < 9; ++i) sh[i] += light * (b[i] * weight);
        }
    }
    for (int i = 0; i < 9; ++i) sh[i] *= kFold[i];
    return sh;
}

glm::vec3 sh_irradiance(const std::array<glm::vec3, 9>& sh, const glm::vec3& n) {
    const std::array<float, 9> b = basis(n);
    glm::vec3 e(0.0f);
    for (int i = 0; i < 9; ++i) e += sh[i] * b[i];
    return e;
}

}  // namespace furlab
