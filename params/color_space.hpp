// color_space.hpp: the colour arithmetic of the linear lighting space (View's
// lighting_space, exposure, tonemap): sRGB decoding of the panel's colours on upload,
// the grade (exposure, tone curve, sRGB encoding) that shaders/grade.glsl applies to
// the frame, here on the CPU for the tests and for what the CPU itself shades. Not
// here: where the grade runs (renderer/renderer_post.cpp), nor any GL.
#pragma once

#include "params/fur_params.hpp"

#include <glm/vec3.hpp>

namespace furlab {

// IEC 61966-2-1's transfer function and its inverse, per channel (0..1; values
// outside are clamped, as the GL's sRGB textures and framebuffers do).
float srgb_to_linear(float c);
float linear_to_srgb(float c);
glm::vec3 srgb_to_linear(const glm::vec3& c);
glm::vec3 linear_to_srgb(const glm::vec3& c);

// The tone curve on linear light: none clips at 1; filmic is Narkowicz's fit of
// the ACES curve, x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), on 0.6 x (his
// scale, which puts mid-grey where ACES puts it).
glm::vec3 tonemapped(const glm::vec3& linear, Tonemap curve);

// What the frame shows for linear light `linear`: times 2^exposure, through the
// curve, sRGB-encoded (0..1).
glm::vec3 graded(const glm::vec3& linear, float exposure, Tonemap curve);

// A colour of the panel (sRGB, as shown) as the shaders take it under `p`'s
// lighting space: decoded to linear light, or as it is for display.
glm::vec3 shading_color(const glm::vec3& srgb, const Look& p);

}  // namespace furlab
