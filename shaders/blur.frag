#version 330 core
// blur.frag: one direction of the separable Gaussian blur (seed: "Blur"), run twice.
// The second pass mixes the blurred frame with the sharp one by a mask: 1 everywhere
// for `blur=full` (the seed's whole-frame blur); for `blur=edges` (the author's wish)
// the mask comes from the object's coverage in alpha, so only the contour is filtered
// and the interior keeps its detail. Its last pass also grades a frame lit in linear
// light (grade.glsl); with u_filter 0 it only grades.
// Written with blocks, not early returns: llvmpipe ran the code after a return for
// every pixel of its group, masked; this form measured 10 ms against 13 at 640x480.

#include "grade.glsl"

uniform sampler2D u_source;      // pass 1: the frame; pass 2: the horizontally blurred frame
uniform sampler2D u_sharp;       // the unblurred frame (pass 2)
uniform vec2 u_direction;        // one texel along x or y
uniform float u_blur_radius;     // Gaussian sigma in pixels
uniform int u_final;             // 0: first pass, 1: second pass (mix and make opaque)
uniform int u_edges_only;
uniform int u_filter;            // 0: no blur, no contour filter: the sharp frame, graded

in vec2 v_texcoord;
out vec4 frag_color;

void main() {
    float sigma = max(u_blur_radius, 0.3);
    int taps = int(ceil(2.5 * sigma));
    vec4 center = texture(u_source, v_texcoord);
    bool flat_alpha = u_filter == 0;  // no blur, no contour filter: the sharp frame, graded
    if (u_filter != 0 && u_edges_only != 0) {
        // Far from the contour (coverage 0 or 1 at both ends of the kernel as at its
        // centre) the mask is 0: skip the kernel, which is most of the frame.
        float a0 = texture(u_source, v_texcoord - float(taps) * u_direction).a;
        float a1 = texture(u_source, v_texcoord + float(taps) * u_direction).a;
        flat_alpha = (center.a < 0.001 || center.a > 0.999) && abs(a0 - center.a) < 0.001 && abs(a1 - center.a) < 0.001;
    }
    vec4 result;
    if (flat_alpha) {
        result = u_final == 0 ? center : texture(u_sharp, v_texcoord);
    } else {
        vec4 sum = center;
        float weight = 1.0;
        for (int i = 1; i <= taps; ++i) {
            float w = exp(-0.5 * float(i * i) / (sigma * sigma));
            sum += w * (texture(u_source, v_texcoord + float(i) * u_direction) +
                        texture(u_source, v_texcoord - float(i) * u_direction));
            weight += 2.0 * w;
        }
        vec4 blurred = sum / weight;
        if (u_final == 0) {
            result = blurred;
        } else {
            vec4 sharp = texture(u_sharp, v_texcoord);
            float mask = 1.0;
            if (u_edges_only != 0) {
                // Coverage is 1 inside the model and 0 on the background; its blurred value is
                // strictly between only near the contour.
                float c = blurred.a;
                mask = clamp(4.0 * c * (1.0 - c) * 1.5, 0.0, 1.0);
                if (max(sharp.a, c) > 0.999 && min(sharp.a, c) > 0.999) mask = 0.0;
            }
            result = mix(sharp, blurred, mask);
        }
    }
    if (u_final == 0) frag_color = result;
    else frag_color = vec4(graded(result, v_texcoord), 1.0);
}
