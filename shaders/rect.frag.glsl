#version 330 core
// Filled axis-aligned rectangles: the colour as is (edges fall on the quad).
in vec2 v_local;
in vec4 v_params;
in vec4 v_color;
out vec4 frag_color;
void main() { frag_color = v_color; }
