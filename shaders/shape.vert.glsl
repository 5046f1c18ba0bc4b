#version 330 core
// Shared vertex stage of every primitive batch (rects, lines, circles, sectors).
// Positions arrive in pixels (origin top-left, y down); u_viewport maps them to clip space.
// a_local and a_params are the primitive's own coordinates and sizes, passed to the fragment
// stage, which computes antialiased coverage from them.
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_local;
layout(location = 2) in vec4 a_params;
layout(location = 3) in vec4 a_color;
uniform vec2 u_viewport;
out vec2 v_local;
out vec4 v_params;
out vec4 v_color;
void main() {
  v_local = a_local;
  v_params = a_params;
  v_color = a_color;
  gl_Position = vec4(2.0 * a_pos.x / u_viewport.x - 1.0, 1.0 - 2.0 * a_pos.y / u_viewport.y, 0.0, 1.0);
}
