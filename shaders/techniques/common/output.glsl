// Every technique's fragment output: sRGB-encoded colour, alpha 1 = covered (the comparison's coverage), and
// the uv of the surface point the pixel shows (after any parallax shift) in a second target, where the
// comparison measures position error in texels against the truth's uv (renderer/comparison.h).
#include "common/color.glsl"
layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_surface_uv;
// Alpha > 0: the pass draws the technique's triangles as lines of this sRGB colour (renderer::DrawInputs).
uniform vec4 u_wire_color;
void write_color(vec3 linear_color, vec2 surface_uv) {
    out_color = u_wire_color.a > 0.0 ? vec4(u_wire_color.rgb, 1.0) : vec4(linear_to_srgb(linear_color), 1.0);
    out_surface_uv = vec4(surface_uv, 0.0, 1.0);
}
