#version 330 core
// background_polygon.frag: the seed's procedural fringe. Alpha comes from the
// distance to the centre (strands end at the fur length) and from the angle between
// the position and an up vector through a sine (strands radiating from the rim),
// combined by a smoothstep as in the fur function. Its normals lean away from the
// centre, and the sine's phase follows the model's rotation so the fringe seems to
// turn with the sphere; they are lit as the coat is, without its highlight
// (lighting.glsl). Sphere only, as in the report.

#include "layers.glsl"
#include "lighting.glsl"

uniform float u_polygon_phase;     // model rotation about the view axis, radians
uniform float u_polygon_radius;    // sphere radius in the same units as v_local
uniform vec3 u_view_light;         // light direction in view space

in vec2 v_local;
out vec4 frag_color;

void main() {
    float r = length(v_local) / u_polygon_radius;
    float h = (r - 1.0) / u_length;          // height in the coat, 0 at the rim
    if (h < 0.0 || h > 1.0) discard;
    // The angle to the up vector; strands as dense around the rim as on the sphere.
    float angle = atan(v_local.x, v_local.y);
    float strands = u_frequency / kPi * 2.0;
    float value = abs(sin(strands * 0.5 * (angle + u_polygon_phase)));
    float alpha = u_fin_opacity * smoothstep(h, u_sharpness * h + 1e-3, value) * (1.0 - h);
    if (alpha < 1.0 / 255.0) discard;
    // Normals lean away from the centre, towards the viewer at the rim.
    vec3 n = normalize(vec3(normalize(v_local) * 0.8, 0.6));
    float diffuse = max(dot(n, normalize(u_view_light)), 0.0);
    vec3 color = fur_attenuation(h) * fur_matte(h, diffuse);
    frag_color = vec4(color, alpha);
}
