// markings.glsl: tabby stripes, a coat marking drawn over the model's UVs: dark
// bands across the texture's s direction (on the sphere, from pole to pole), their
// edges waved so that they read as a cat's mackerel stripes rather than a barcode.
// They multiply the coat's colour as a colour map does, for the shells, the march and
// the fins alike. Declared here as shader parameters, so the panel, presets and the
// library's "Short tabby" set them with no C++ change. Not here: markings that follow
// the body rather than the UVs (paint a colour map for those, on the layout that
// View > Export UV layout writes).
#ifndef FURLAB_MARKINGS_GLSL
#define FURLAB_MARKINGS_GLSL

uniform float u_stripes;         // @param min=0 max=1 default=0 label="Stripes"
uniform float u_stripe_count;    // @param min=1 max=40 default=10 label="Stripe count"
uniform float u_stripe_waviness; // @param min=0 max=1 default=0.4 label="Stripe waviness"

// The factor on the coat's colour at texture point `uv`: exactly 1 without stripes,
// so a look that does not use them draws what it drew before.
vec3 coat_markings(vec2 uv) {
    // No early return for u_stripes 0, and fur.glsl's parabolic sine (within 1.1e-3, a
    // band within half an 8-bit step): llvmpipe runs what follows a return for every
    // fragment, stripes or not, and three exact sines were 11% of the default look's
    // shells (docs/speed.md). Without stripes the factor is still exactly 1 (mix by 0).
    const float two_pi = 6.28318531;
    // Whole waves along t, so the bands close where t wraps round as s does.
    float wave = 0.06 * fur_fast_sin(two_pi * 2.0 * uv.t) + 0.035 * fur_fast_sin(two_pi * (5.0 * uv.t + 3.0 * uv.s));
    float phase = u_stripe_count * uv.s + u_stripe_waviness * u_stripe_count * wave;
    // Narrower dark bands than light ones, with soft edges.
    float band = smoothstep(0.25, 0.75, 0.5 + 0.5 * fur_fast_sin(two_pi * phase));
    // Darker and a little warmer in the bands, as a tabby's are.
    vec3 dark = vec3(0.22, 0.2, 0.18);
    return mix(vec3(1.0), dark, u_stripes * band);
}

#endif
