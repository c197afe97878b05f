#version 450 core
// Flat colour for the debug lines (already sRGB codes).
in vec3 line_color;
layout(location = 0) out vec4 out_color;
void main() { out_color = vec4(line_color, 1.0); }
