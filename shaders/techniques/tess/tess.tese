#version 450 core
// Tessellation evaluation: interpolate the patch, move the point by the height convention.
#include "techniques/common/surface.glsl"

layout(triangles, equal_spacing, ccw) in;

in PatchVertex {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
} te_in[];

out DisplacedData {
    vec3 world_position;
    vec3 base_position;
    vec3 normal;
    vec2 uv;
} te_out;

void main() {
    vec3 c = gl_TessCoord;
    precise vec3 base = c.x * te_in[0].world_position + c.y * te_in[1].world_position + c.z * te_in[2].world_position;
    vec3 n = normalize(c.x * te_in[0].normal + c.y * te_in[1].normal + c.z * te_in[2].normal);
    vec2 uv = c.x * te_in[0].uv + c.y * te_in[1].uv + c.z * te_in[2].uv;
    vec3 displaced = displace_point(base, n, height_at(uv), u_height_scale);
    te_out.world_position = displaced;
    te_out.base_position = base;
    te_out.normal = n;
    te_out.uv = uv;
    gl_Position = frame.view_projection * vec4(displaced, 1.0);
}
