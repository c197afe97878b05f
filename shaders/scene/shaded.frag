#version 450 core
// Flat (face normal from screen-space derivatives) or smooth (interpolated vertex normal) shading.
// Variant: SHADING_FLAT.
#include "common/lighting.glsl"
#include "common/color.glsl"

in VertexData {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
    vec4 tangent;
} fs_in;

layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_surface_uv;  // as techniques/common/output.glsl: the uv this pixel shows
uniform vec4 u_wire_color;                      // as techniques/common/output.glsl: lines' colour when a > 0

void main() {
#ifdef SHADING_FLAT
    // Screen-space derivatives of the position span the triangle's plane and their cross product faces the eye.
    vec3 n = normalize(cross(dFdx(fs_in.world_position), dFdy(fs_in.world_position)));
#else
    vec3 n = normalize(fs_in.normal);
    if (!gl_FrontFacing) n = -n;
#endif
    vec3 color = shade(n, fs_in.world_position, surface_albedo(fs_in.uv), 1.0);
    out_color = vec4(linear_to_srgb(color), 1.0);
    if (u_wire_color.a > 0.0) out_color = vec4(u_wire_color.rgb, 1.0);
    out_surface_uv = vec4(fs_in.uv, 0.0, 1.0);
}
