#version 330 core
// shell.frag: the seed's fur function and lighting, per fragment of a shell layer.
//   value     = abs(sin(f*2*s) + sin(f*t))
//   threshold = (2/sqrt(f)) * ((layer-1)/N)          (scaled by `density`, 1 = seed)
//   alpha     = smoothstep(threshold, sharpness*threshold, value/sqrt(f))
// Strand normals lean along the gradient of `value` (analytic by default, the seed's
// dFdx/dFdy as an option), and ambient, diffuse and specular fall off towards the
// inner shells: the seed's cheap self-shadowing.

in vec2 v_uv;
in vec3 v_light;   // (N.L, T.L, B.L), see shell.vert
in vec3 v_half;    // (N.H, T.H, B.H)
flat in float v_layer;

uniform int u_pass;
uniform int u_shells;
uniform float u_frequency;
uniform float u_sharpness;
uniform float u_density;
uniform vec3 u_root_color;
uniform vec3 u_tip_color;
uniform float u_ambient;
uniform float u_diffuse;
uniform float u_specular;
uniform float u_shininess;
uniform float u_inner_shadow;
uniform float u_normal_tilt;
uniform int u_normal_tilt_mode;   // 0: analytic, 1: screen-space (seed)

out vec4 frag_color;

// sin(f*2*s) + sin(f*t): the seed's value is its absolute value; its sign is kept
// for the gradient.
float fur_sum(vec2 st, float f) {
    return sin(f * 2.0 * st.s) + sin(f * st.t);
}

// d(value)/d(s,t) = sign(sum) * d(sum)/d(s,t), exact because the function is analytic
// (unlike a pixel-footprint estimate). Evaluated only for fragments that survive the
// alpha test: on a software rasteriser the cosines are a large part of what a
// discarded fragment would otherwise cost.
vec2 fur_gradient(vec2 st, float f, float sum) {
    float sign_g = sum >= 0.0 ? 1.0 : -1.0;
    return sign_g * vec2(2.0 * f * cos(f * 2.0 * st.s), f * cos(f * st.t));
}

float fur_alpha(float value, float layer, float shells, float f) {
    float h = (layer - 1.0) / shells;
    float threshold = (2.0 / sqrt(f)) * (1.0 - u_density * (1.0 - h));
    float upper = u_sharpness * threshold;
    float x = value / sqrt(f);
    // smoothstep(e0, e1, x) is undefined for e0 >= e1: at threshold 0 (the first shell
    // at full density) every fragment is strand.
    if (upper <= threshold) return x >= threshold ? 1.0 : 0.0;
    return smoothstep(threshold, upper, x);
}

void main() {
    float f = u_frequency;
    float shells = float(max(u_shells, 1));
    float sum = fur_sum(v_uv, f);
    float value = abs(sum);

    float alpha = 1.0;
    if (u_pass != 0) {
        alpha = fur_alpha(value, v_layer, shells, f);
        // Transparent fragments cost blending for nothing.
        if (alpha < 1.0 / 255.0) discard;
    }

    vec2 lean;
    if (u_normal_tilt_mode == 1) {
        // The seed: screen-space derivatives of the continuous function (not of alpha,
        // whose steps would make every strand's rim glow).
        lean = vec2(dFdx(value), dFdy(value));
    } else {
        // Normalised so a tilt of 1 leans by at most about 45 degrees at any frequency.
        lean = fur_gradient(v_uv, f, sum) / (2.0 * f);
    }
    // Tilted normal n' = N - k (lean.x T + lean.y B), |n'|^2 = 1 + k^2 |lean|^2 for an
    // orthonormal frame; its dot products follow from the frame's.
    vec2 k_lean = u_normal_tilt * lean;
    float inv_len = inversesqrt(1.0 + dot(k_lean, k_lean));
    float n_dot_l = (v_light.x - dot(k_lean, v_light.yz)) * inv_len;
    float n_dot_h = (v_half.x - dot(k_lean, v_half.yz)) * inv_len;

    float h = v_layer / shells;
    vec3 base_color = mix(u_root_color, u_tip_color, h);
    float attenuation = mix(1.0 - u_inner_shadow, 1.0, h);

    float diffuse = max(n_dot_l, 0.0);
    // No highlight on the side of the surface turned away from the light.
    float lit_side = step(0.0, v_light.x);
    float specular = lit_side * pow(max(n_dot_h, 0.0), u_shininess);

    vec3 color = attenuation * (base_color * (u_ambient + u_diffuse * diffuse) + u_specular * specular * vec3(1.0));
    frag_color = vec4(color, alpha);
}
