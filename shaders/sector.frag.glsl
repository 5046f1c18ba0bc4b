#version 330 core
// Annular sectors. v_local = offset from the centre in pixels (y down); v_params =
// (inner radius, outer radius, start angle, end angle), angles in screen radians
// (atan(y, x) with y down). The angular edges are antialiased by their arc distance.
in vec2 v_local;
in vec4 v_params;
in vec4 v_color;
out vec4 frag_color;
const float PI = 3.14159265358979;
void main() {
  float d = length(v_local);
  float radial = clamp(v_params.y + 0.5 - d, 0.0, 1.0) * clamp(d - v_params.x + 0.5, 0.0, 1.0);
  float mid = 0.5 * (v_params.z + v_params.w);
  float half_width = 0.5 * (v_params.w - v_params.z);
  float delta = mod(atan(v_local.y, v_local.x) - mid + PI, 2.0 * PI) - PI;
  float angular = clamp((half_width - abs(delta)) * d + 0.5, 0.0, 1.0);
  float coverage = radial * angular;
  if (coverage <= 0.0) discard;
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
