#version 330 core
// Segments with round caps. v_local = (along, across) from the segment's midpoint in pixels;
// v_params.xy = (half length, half width). Coverage is the distance to the core segment,
// antialiased over one pixel.
in vec2 v_local;
in vec4 v_params;
in vec4 v_color;
out vec4 frag_color;
void main() {
  float dx = max(abs(v_local.x) - v_params.x, 0.0);
  float d = length(vec2(dx, v_local.y));
  float hw = max(v_params.y, 0.5);
  float coverage = clamp(hw + 0.5 - d, 0.0, 1.0) * min(1.0, 2.0 * v_params.y);
  if (coverage <= 0.0) discard;
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
