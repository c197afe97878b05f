#version 450 core
// The viewer's debug views of a surface (app/viewer/debug_views.cpp). One variant per view:
// DEBUG_UV_CHECKER (8x8 checker per UV unit, red/green ramps for u/v), DEBUG_WORLD_NORMAL, DEBUG_TANGENT,
// DEBUG_BITANGENT (unit vector v shown as colour v/2 + 1/2), DEBUG_TBN_BASE (plain grey under the basis
// lines), DEBUG_HEIGHT_MAP, DEBUG_NORMAL_MAP (the maps as colour on the mesh), DEBUG_HEIGHT_COLOR (the seed's
// RecolorFromY: grey (y - min y) / (max y - min y) over the mesh, u_y_range = (min y, max y), white highest).
#include "common/shared_layout.h"
#include "common/color.glsl"
#include "common/lighting.glsl"

layout(binding = RELIEF_TEX_HEIGHT) uniform sampler2D height_map;
layout(binding = RELIEF_TEX_NORMAL) uniform sampler2D normal_map;

in VertexData {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
    vec4 tangent;
} fs_in;

layout(location = 0) out vec4 out_color;

uniform vec2 u_y_range;

void main() {
    vec3 n = normalize(fs_in.normal);
    vec3 t = normalize(fs_in.tangent.xyz - n * dot(n, fs_in.tangent.xyz));
    vec3 b = fs_in.tangent.w * cross(n, t);
    vec3 srgb;
#if defined(DEBUG_UV_CHECKER)
    vec2 cell = floor(fs_in.uv * 8.0);
    float check = mod(cell.x + cell.y, 2.0);
    vec2 f = fract(fs_in.uv);
    // Light and dark squares tinted by u (red) and v (green), so flips and seams show at a glance.
    srgb = mix(vec3(0.25), vec3(0.9), check) * vec3(0.55 + 0.45 * f.x, 0.55 + 0.45 * f.y, 0.6);
#elif defined(DEBUG_WORLD_NORMAL)
    srgb = n * 0.5 + 0.5;
#elif defined(DEBUG_TANGENT)
    srgb = t * 0.5 + 0.5;
#elif defined(DEBUG_BITANGENT)
    srgb = b * 0.5 + 0.5;
#elif defined(DEBUG_TBN_BASE)
    srgb = linear_to_srgb(shade(n, fs_in.world_position, vec3(0.35), 1.0));
#elif defined(DEBUG_HEIGHT_MAP)
    srgb = vec3(texture(height_map, fs_in.uv).r);
#elif defined(DEBUG_NORMAL_MAP)
    srgb = texture(normal_map, fs_in.uv).rgb;
#elif defined(DEBUG_HEIGHT_COLOR)
    srgb = vec3(clamp((fs_in.world_position.y - u_y_range.x) / max(u_y_range.y - u_y_range.x, 1e-20), 0.0, 1.0));
#else
#error "debug_surface.frag needs a DEBUG_* variant"
#endif
    out_color = vec4(srgb, 1.0);
}
