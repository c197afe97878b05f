#version 450 core
// Test-only Lambert shading with an optional tangent-space normal map in MikkTSpace's per-pixel form
// (bake/map_baker.h): N, T interpolated and NOT normalised, B = w * cross(N, T),
// n = normalize(t.x*T + t.y*B + t.z*N), t decoded with Relief's 8-bit encoding.
#include "shaders/common/normal_encoding.glsl"

layout(location = 1) uniform vec3 u_light;    // unit direction towards the light
layout(location = 2) uniform int u_use_map;   // 1: normal-mapped, 0: the vertex normal
layout(binding = 0) uniform sampler2D u_normal_map;

in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_uv;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 n = normalize(v_normal);
    if (u_use_map == 1) {
        vec3 N = v_normal, T = v_tangent.xyz;
        vec3 B = v_tangent.w * cross(N, T);
        vec3 t = decode_normal(texture(u_normal_map, v_uv).rgb);
        n = normalize(t.x * T + t.y * B + t.z * N);
    }
    float shade = 0.1 + 0.9 * max(dot(n, u_light), 0.0);
    out_color = vec4(shade, shade, shade, 1.0);
}
