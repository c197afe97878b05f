#version 450 core
// The ground truth: the displaced mesh shaded with its own interpolated vertex normals. With TRUTH_SHADOWS the
// direct light is scaled by a shadow map of the same displaced mesh seen from the light, the truth the parallax
// family's self-shadowing is compared with (renderer/techniques/truth/truth.cpp says why a shadow map).
#include "common/lighting.glsl"
#include "common/color.glsl"

#ifndef TRUTH_SHADOWS
#define TRUTH_SHADOWS 0
#endif

in VertexData {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
    vec4 tangent;
} fs_in;

layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_surface_uv;  // as techniques/common/output.glsl: the uv this pixel shows
uniform vec4 u_wire_color;                      // as techniques/common/output.glsl: lines' colour when a > 0

#if TRUTH_SHADOWS
uniform mat4 u_light_matrix;          // world -> the shadow map's clip space
uniform float u_shadow_normal_offset; // world units: lookups move off the surface so it does not shadow itself
uniform float u_shadow_texel;         // 1 / the map's size
layout(binding = RELIEF_TEX_SHADOW) uniform sampler2DShadow shadow_map;

// Share of the light reaching p: 3x3 taps of the hardware's 2x2 comparison (an edge about two shadow texels wide).
float light_visibility(vec3 p, vec3 n) {
    vec4 c = u_light_matrix * vec4(p + n * u_shadow_normal_offset, 1.0);
    vec3 q = c.xyz / c.w * 0.5 + 0.5;
    if (any(lessThan(q, vec3(0.0))) || any(greaterThan(q, vec3(1.0)))) return 1.0;
    float sum = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) sum += texture(shadow_map, vec3(q.xy + vec2(x, y) * u_shadow_texel, q.z));
    return sum / 9.0;
}
#endif

void main() {
    vec3 n = normalize(fs_in.normal);
    if (!gl_FrontFacing) n = -n;
    float shadow = 1.0;
#if TRUTH_SHADOWS
    // The geometric normal for the offset: the shading normal may point away from the triangle's plane.
    vec3 face = normalize(cross(dFdx(fs_in.world_position), dFdy(fs_in.world_position)));
    if (dot(face, n) < 0.0) face = -face;
    shadow = light_visibility(fs_in.world_position, face);
#endif
    vec3 color = shade(n, fs_in.world_position, surface_albedo(fs_in.uv), shadow);
    out_color = u_wire_color.a > 0.0 ? vec4(u_wire_color.rgb, 1.0) : vec4(linear_to_srgb(color), 1.0);
    out_surface_uv = vec4(fs_in.uv, 0.0, 1.0);
}
