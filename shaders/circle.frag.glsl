#version 330 core
// Discs and rings. v_local = offset from the centre in pixels; v_params.xy = (outer radius,
// inner radius; 0 for a disc).
in vec2 v_local;
in vec4 v_params;
in vec4 v_color;
out vec4 frag_color;
void main() {
  float d = length(v_local);
  float coverage = clamp(v_params.x + 0.5 - d, 0.0, 1.0);
  if (v_params.y > 0.0) coverage *= clamp(d - v_params.y + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
