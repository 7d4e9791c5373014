// environment.hpp: the light around a model (Scene's environment): a generated studio
// or sky, or a Radiance .hdr panorama, as a linear-light equirectangular image, and
// its diffuse light as nine spherical-harmonic coefficients. The panorama's u runs
// round +y from -z (u 0.25 is -x, the left; 0.75 is +x), v from the zenith down.
// No GL (the renderer uploads it), no files of its own (the cache reads them).
#pragma once

#include "assets/image_io.hpp"
#include "params/fur_params.hpp"

#include <array>
#include <glm/vec3.hpp>

namespace furlab {

// The generated panoramas, 256x128 (the studio: a large soft box up and to the
// right of the camera, a strip light on the left, a grey room; the sky: a blue
// zenith, a pale horizon, a brown ground and a small sun up and to the right).
FloatImage generated_environment(Environment kind);

// The direction of a panorama's texel centre (x, y), and back.
glm::vec3 panorama_direction(int x, int y, int width, int height);

// The irradiance over pi (what a white Lambert surface reflects) for normal n is
// sum_i sh[i] * Y_i(n), with Y_i the real spherical harmonics of bands 0..2 in the
// order (1, y, z, x, xy, yz, 3z^2-1, xz, x^2-y^2) and their constants folded into sh:
// Ramamoorthi and Hanrahan's nine numbers. A uniform panorama of light 1 gives 1.
std::array<glm::vec3, 9> irradiance_sh(const FloatImage& panorama);
// The same sum, evaluated (the CPU twin of shaders/environment.glsl's).
glm::vec3 sh_irradiance(const std::array<glm::vec3, 9>& sh, const glm::vec3& n);

}  // namespace furlab
