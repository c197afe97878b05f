// Every technique's fragment output: sRGB-encoded colour, alpha 1 = covered (the comparison's coverage).
#include "common/color.glsl"
layout(location = 0) out vec4 out_color;
void write_color(vec3 linear_color) { out_color = vec4(linear_to_srgb(linear_color), 1.0); }
