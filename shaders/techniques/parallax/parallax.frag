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
#include "techniques/common/parallax_ray.glsl"

uniform int u_min_steps;
uniform int u_max_steps;
uniform int u_refine_steps;

const int kLoopLimit = 512;

void main() {
    ParallaxRay ray = parallax_ray();
    vec2 uv_per_depth = ray.uv_per_depth;
    float s = ray.s, cos_view = ray.cos_view;
    vec3 dir = ray.dir;

    vec2 uv = fs_in.uv;
    float depth_hit = 0.0;
#if PARALLAX_METHOD == 0
    float h0 = counted_height(uv);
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

    shade_parallax_hit(ray, depth_hit, uv);
}
