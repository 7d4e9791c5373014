#version 330 core
// skin.frag: the skinning pass (skin.vert) draws nothing: it runs with the rasterizer
// off, so GL never runs this stage. The file is here because every row of the program
// table is a vertex and a fragment file (the live-shader editor, the shader check and
// the reload key on both).

out vec4 o_color;

void main() { o_color = vec4(0.0); }
