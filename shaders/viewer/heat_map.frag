#version 450 core
// Error heat map of a pane against the ground truth, the same scale as maps::difference_heat_map: the
// largest channel difference in 8-bit codes, black = equal, through red and yellow to white at full_scale.
layout(binding = 0) uniform sampler2D pane_image;
layout(binding = 1) uniform sampler2D truth_image;
layout(location = 0) uniform float full_scale;  // codes

in vec2 uv;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 d = abs(texture(pane_image, uv).rgb - texture(truth_image, uv).rgb) * 255.0;
    float e = clamp(max(d.r, max(d.g, d.b)) / full_scale, 0.0, 1.0);
    out_color = vec4(clamp(3.0 * e, 0.0, 1.0), clamp(3.0 * e - 1.0, 0.0, 1.0), clamp(3.0 * e - 2.0, 0.0, 1.0), 1.0);
}
