#version 330 core
// background_polygon.vert: the seed's own silhouette fix: one camera-facing square
// through the centre of the sphere, a little larger than the furred sphere. The
// corners come from the square's centre and the camera's right and up vectors.

#include "blocks.glsl"  // u_view_proj

layout(location = 0) in vec2 a_corner;   // (-1,-1) .. (1,1)

uniform vec3 u_polygon_center;
uniform vec3 u_polygon_right;   // scaled by the half-size
uniform vec3 u_polygon_up;

out vec2 v_local;   // position in sphere radii from the centre

void main() {
    v_local = a_corner * length(u_polygon_right);
    vec3 world = u_polygon_center + a_corner.x * u_polygon_right + a_corner.y * u_polygon_up;
    gl_Position = u_view_proj * vec4(world, 1.0);
}
