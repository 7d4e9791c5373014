#version 330 core
// skin.vert: poses a skinned model once a frame (renderer/renderer_skin.cpp). Each
// vertex of the bind pose is moved by its up to four joints' matrices, blended by its
// weights (linear blend skinning), and captured by transform feedback into the buffer
// every shell, fin, shadow and march pass then reads, so the cost of skinning does not
// grow with the number of shells. Nothing is drawn: the rasterizer is off. Each vertex
// is also posed as the clip had it a moment ago (the second half of the matrices): the
// difference is its root's drag, which bends the fur as the inertia's lag does.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;
layout(location = 3) in vec2 a_uv;
layout(location = 5) in uvec4 a_joints;
layout(location = 6) in vec4 a_weights;

// One joint's matrix a row of four texels (its columns), RGBA32F: the pose now in
// rows 0..u_joint_count-1, a moment ago in the next u_joint_count rows.
uniform sampler2D u_joint_matrices;
uniform int u_joint_count;

// The captured vertex, laid out as the mesh's own (geometry/mesh.hpp's Vertex).
out vec3 o_position;
out vec3 o_normal;
out vec4 o_tangent;
out vec2 o_uv;
out vec3 o_lag;  // where the root was a moment ago, less where it is

mat4 joint_matrix(int row) {
    return mat4(texelFetch(u_joint_matrices, ivec2(0, row), 0), texelFetch(u_joint_matrices, ivec2(1, row), 0),
                texelFetch(u_joint_matrices, ivec2(2, row), 0), texelFetch(u_joint_matrices, ivec2(3, row), 0));
}

// The skin's blend of its joints' matrices, from row `first` on.
mat4 blended(int first) {
    ivec4 j = ivec4(a_joints) + first;
    return a_weights.x * joint_matrix(j.x) + a_weights.y * joint_matrix(j.y) + a_weights.z * joint_matrix(j.z) +
           a_weights.w * joint_matrix(j.w);
}

void main() {
    mat4 m = blended(0);
    o_position = (m * vec4(a_position, 1.0)).xyz;
    o_lag = (blended(u_joint_count) * vec4(a_position, 1.0)).xyz - o_position;
    // The blend's linear part turns the frame; the model's joints do not shear, so
    // its inverse transpose is not needed (uniform scale only changes the length).
    mat3 r = mat3(m);
    vec3 n = r * a_normal;
    o_normal = length(n) > 1e-12 ? normalize(n) : a_normal;
    vec3 t = r * a_tangent.xyz;
    t -= o_normal * dot(o_normal, t);
    o_tangent = vec4(length(t) > 1e-12 ? normalize(t) : a_tangent.xyz, a_tangent.w);
    o_uv = a_uv;
    gl_Position = vec4(o_position, 1.0);
}
