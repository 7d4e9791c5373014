#version 330 core
// ground.frag: the shadow catcher. The ground itself is not drawn: only the key
// light's shadow on it, as black laid over what is behind with the shadow's strength
// as alpha, fading out with the distance from under the model. Its shadow is the
// model's (the shadow map) and the fur's (the opacity map's deepest sum: the ground
// lies below all the fur the light crossed), read as the fur reads them (shadow.glsl).
// One program for every look: both are compiled in, and with self_shadow 0 the fur's
// part is exp(0) = 1.

#define FURLAB_SHADOWS 1
#define FURLAB_SELF_SHADOW 1
#include "shadow.glsl"

in vec3 v_world;

uniform vec3 u_ground_center;
uniform float u_ground_fade_from;  // the shadow fades out from this distance ...
uniform float u_ground_fade_to;    // ... to this one
uniform float u_ground_darkness;   // the alpha of a full shadow

out vec4 frag_color;

void main() {
    float light = fur_key_light_at((u_shadow_matrix * vec4(v_world, 1.0)).xyz);
    float fade = 1.0 - smoothstep(u_ground_fade_from, u_ground_fade_to, distance(v_world.xz, u_ground_center.xz));
    frag_color = vec4(0.0, 0.0, 0.0, u_ground_darkness * (1.0 - light) * fade);
}
