#version 450 core
// The parallax family, one shader, variant PARALLAX_METHOD (and PARALLAX_SHADOWS, PARALLAX_SILHOUETTE):
//   0 offset limiting (Welsh 2004): uv' = uv + (1 - h(uv)) * s * V_t, one sample, no division by cos
//   1 steep parallax: linear search in depth layers, first layer under the surface
//   2 parallax occlusion mapping: linear search, sample count scaled by the view angle, then the
//     intersection of the ray with the segment between the last two samples
//   3 relief mapping: linear search, then binary search between the last two samples
// The ray marches down from the polygon (h = 1) towards depth s (h = 0): the height convention.
// Options: self-shadowing (march towards the light from the hit), silhouette clipping on curved meshes
// (the tangent plane bends away by curvature*dist^2/2: rays that leave the relief without a hit are discarded).
#include "common/lighting.glsl"
#include "techniques/common/surface.glsl"
#include "techniques/common/uv_frame.glsl"
#include "techniques/common/output.glsl"
#include "techniques/common/mesh_varyings.glsl"

#ifndef PARALLAX_METHOD
#define PARALLAX_METHOD 2
#endif
#ifndef PARALLAX_SHADOWS
#define PARALLAX_SHADOWS 0
#endif
#ifndef PARALLAX_SILHOUETTE
#define PARALLAX_SILHOUETTE 0
#endif

uniform int u_min_steps;
uniform int u_max_steps;
uniform int u_refine_steps;
uniform int u_shadow_steps;

const int kLoopLimit = 512;

vec3 g_n = vec3(0.0, 0.0, 1.0), g_dpdu = vec3(1.0, 0.0, 0.0), g_dpdv = vec3(0.0, 1.0, 0.0);
mat2 g_inv_gram = mat2(1.0);
float g_bend = 0.0;  // depth (in units of s) the curved surface drops below the tangent plane per unit depth^2 marched

// A world direction's tangential part in uv units.
vec2 uv_of(vec3 d) { return g_inv_gram * vec2(dot(g_dpdu, d), dot(g_dpdv, d)); }

// Depth (units of s, 0 = polygon) of the relief under uv, at ray depth d (for the curvature term).
float surface_depth(vec2 uv, float d) { return 1.0 - height_at(uv) + g_bend * d * d; }

void main() {
    vec3 p = fs_in.world_position;
    g_n = normalize(fs_in.normal);
    vec3 dpdu, dpdv;
    uv_frame(p, fs_in.uv, dpdu, dpdv);
    g_dpdu = dpdu - g_n * dot(g_n, dpdu);
    g_dpdv = dpdv - g_n * dot(g_n, dpdv);
    g_inv_gram = inverse(mat2(dot(g_dpdu, g_dpdu), dot(g_dpdu, g_dpdv), dot(g_dpdu, g_dpdv), dot(g_dpdv, g_dpdv)));
    float s = max(u_height_scale, 1e-6);

    vec3 dir = normalize(p - frame.camera_position.xyz);  // eye -> surface
    float cos_view = max(-dot(dir, g_n), 1e-3);
    vec2 uv_per_depth = uv_of(dir) * (s / cos_view);       // uv travelled per unit depth (units of s)
    g_bend = 0.0;
#if PARALLAX_SILHOUETTE
    {
        float curvature = 0.5 * (length(dFdx(g_n)) / max(length(dFdx(p)), 1e-8) + length(dFdy(g_n)) / max(length(dFdy(p)), 1e-8));
        float dist_per_depth = length(dir + g_n * cos_view) * s / cos_view;  // tangential world distance per unit depth
        g_bend = 0.5 * curvature * dist_per_depth * dist_per_depth / s;
    }
#endif

    vec2 uv = fs_in.uv;
    float depth_hit = 0.0;
#if PARALLAX_METHOD == 0
    float h0 = height_at(uv);
    uv += (1.0 - h0) * s * uv_of(dir);  // offset limiting: no 1/cos, so the offset never exceeds s
    depth_hit = 1.0 - h0;
#else
#if PARALLAX_METHOD == 2
    int steps = int(mix(float(u_max_steps), float(u_min_steps), cos_view));
#else
    int steps = u_max_steps;
#endif
    float layer = 1.0 / float(max(steps, 1));
    float d = 0.0, prev_d = 0.0;
    float sd = surface_depth(uv, 0.0), prev_sd = sd;
    bool hit = sd <= 0.0;
    for (int i = 0; i < kLoopLimit && !hit; ++i) {
        if (d >= 1.0) break;
        prev_d = d;
        prev_sd = sd;
        d = min(d + layer, 1.0);
        sd = surface_depth(fs_in.uv + uv_per_depth * d, d);
        hit = d >= sd;
    }
#if PARALLAX_SILHOUETTE
    if (!hit) discard;
#endif
     // the ray left the relief layer: beyond the silhouette
    depth_hit = d;
#if PARALLAX_METHOD == 2
    float before = prev_sd - prev_d, after = sd - d;  // > 0 above the surface, <= 0 under it
    float t = before - after > 1e-6 ? before / (before - after) : 1.0;
    depth_hit = mix(prev_d, d, clamp(t, 0.0, 1.0));
#elif PARALLAX_METHOD == 3
    float lo = prev_d, hi = d;
    for (int i = 0; i < u_refine_steps; ++i) {
        float mid = 0.5 * (lo + hi);
        if (mid >= surface_depth(fs_in.uv + uv_per_depth * mid, mid)) hi = mid; else lo = mid;
    }
    depth_hit = hi;
#endif
    uv = fs_in.uv + uv_per_depth * depth_hit;
#endif

    vec3 p_hit = p + dir * (depth_hit * s / cos_view);
    vec3 m = displaced_normal(g_n, dpdu, dpdv, height_gradient(uv));

    float shadow = 1.0;
    vec3 l = light_direction_at(p_hit);
    float cos_light = dot(l, g_n);
#if PARALLAX_SHADOWS
    if (cos_light > 0.0 && depth_hit > 0.0) {
        vec2 uv_per_rise = uv_of(l) * (s / cos_light);  // uv travelled per unit of depth climbed
        int n_steps = max(u_shadow_steps, 1);
        for (int i = 1; i <= n_steps; ++i) {
            float dd = depth_hit * (1.0 - float(i) / float(n_steps));  // ray depth climbing to the polygon
            float occluder = 1.0 - height_at(uv + uv_per_rise * (depth_hit - dd));
            shadow = min(shadow, clamp(1.0 - (dd - occluder) * 12.0, 0.0, 1.0));
        }
    }
#endif
    write_color(shade(m, p_hit, object.base_color.rgb, shadow), uv);
}
