// blocks.glsl: the two uniform blocks every fur program reads, declared once here
// (every stage that includes this file sees the same blocks, as GL requires).
// FurFrame holds what one frame shares; FurCoat one coat's settings and what the
// renderer derives from them, and each draw of a coat binds that coat's block
// (renderer/uniform_blocks.hpp). A setting of the table is the member u_<key> (see
// `furlab params`); furlab fills the blocks by name, so the order here is free, and
// a member it writes no value for is an error that names it. Keep `#if` out of this
// file: every variant of every program must lay the blocks out alike.
// Not here: the passes' own uniforms, u_time, the samplers and the @param uniforms.
#ifndef FURLAB_BLOCKS_GLSL
#define FURLAB_BLOCKS_GLSL

layout(std140) uniform FurFrame {
    mat4 u_view_proj;
    mat4 u_model_matrix;
    vec3 u_eye_pos;
    int u_noise_seed;
    vec3 u_light_dir;         // towards the key light, world space
    float u_wind_strength;
    vec3 u_wind_direction;
    float u_wind_speed;
    // The lagging frame's centre (see u_lag_rotation in FurCoat).
    vec3 u_lag_center;
    float u_wind_turbulence;
    float u_gravity;
    float u_fin_opacity;
    int u_noise_cells;        // lattice cells per noise texture tile
    vec3 u_comb_direction;    // model space; 0,0,0: none (comb.glsl)
    float u_comb_strength;
    // The rig (lighting.glsl, FURLAB_RIG): each light's colour times its intensity, in
    // the shading space, and the fill's and rim's directions (towards them, world space).
    vec3 u_key_light;
    vec3 u_fill_light;
    vec3 u_rim_light;
    vec3 u_fill_dir;
    vec3 u_rim_dir;
    mat4 u_shadow_matrix;           // world to the key's shadow and opacity maps (shadow.glsl)
    vec4 u_opacity_bounds;          // the opacity map's four depths below the fur's front
    float u_self_shadow;
    float u_environment_rotation;   // degrees about +y (environment.glsl)
    float u_environment_intensity;
};

layout(std140) uniform FurCoat {
    vec3 u_root_color;
    float u_length;
    vec3 u_tip_color;
    float u_frequency;
    // The lagging frame's drag, already times inertia / length (zero without inertia
    // or motion): at a root r it is u_lag_rotation x (r - u_lag_center) + u_lag_offset.
    vec3 u_lag_rotation;
    float u_frequency_s;      // f rounded to a multiple of pi, for the s term
    vec3 u_lag_offset;
    int u_shells;             // this coat's layer count
    vec2 u_strand_cells;      // cells per texture unit along (s, t); s whole (wraps)
    float u_strand_reach;     // height fraction a full-length strand reaches
    float u_density;
    float u_sharpness;
    float u_noise_distortion;
    float u_noise_frequency_variation;
    float u_strand_jitter;
    float u_length_variation;
    float u_thickness;
    float u_taper;
    float u_clumping;
    float u_clump_size;
    float u_curl;
    float u_curl_radius;
    float u_color_variation;
    float u_ambient;
    float u_diffuse;
    float u_specular;
    float u_shininess;
    float u_inner_shadow;
    float u_normal_tilt;
    int u_normal_tilt_mode;   // 0: analytic, 1: screen-space (seed)
    float u_tilt_spread;      // mean length of the tilted normals over the pattern
    float u_primary_shift;
    float u_secondary_shift;
    float u_primary_gloss;
    float u_secondary_gloss;
    float u_primary_strength;
    float u_secondary_strength;
    float u_comb_follow;
    float u_skin_lag;         // inertia / length: what a moving skin's drag is scaled by (wind.glsl)
    // Alpha of shell k (index k-1) for a pixel holding many sub-pixel strands, such
    // that the blended stack shows the pattern's average, and each layer's mean
    // coverage alone, for oblique views (geometry/coverage.cpp).
    float u_subpixel_alpha[256];
    float u_subpixel_mean[256];
};

#endif
