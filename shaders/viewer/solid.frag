#version 450 core
// One flat sRGB colour: the wireframe overlay.
layout(location = 0) uniform vec4 color;
layout(location = 0) out vec4 out_color;
void main() { out_color = color; }
