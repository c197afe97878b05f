#version 450 core
// The seed's formula Color = (far - depth)/(far - near) * (levels - 1), with 16-bit levels packed into the
// red (high byte) and green (low byte) channels of an RGBA8 target (the seed's 3.2: heights spread across
// channels); alpha = 1 marks a hit. The window depth is linear in an orthographic view.
layout(location = 1) uniform vec4 u_depth_range;  // x, y: the projection's near/far depth; z, w: the model's near/far

layout(location = 0) out vec4 out_color;

void main() {
    float depth = mix(u_depth_range.x, u_depth_range.y, gl_FragCoord.z);
    float h = clamp((u_depth_range.w - depth) / (u_depth_range.w - u_depth_range.z), 0.0, 1.0);
    uint level = uint(round(h * 65535.0));
    out_color = vec4(float(level >> 8u) / 255.0, float(level & 255u) / 255.0, 0.0, 1.0);
}
