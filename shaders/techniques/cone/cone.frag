#version 450 core
// Cone step mapping (Dummer 2006) and relaxed cone step mapping (Policarpo & Oliveira, GPU Gems 3 ch. 18),
// variant CONE_RELAXED. Each step makes one read, of the cone map's nearest texel under the ray: its own
// height and its cone ratio c (uv per unit of height), as Policarpo & Oliveira's shader reads one texture.
// The cone's apex is that texel's top (maps::cone_ratio_map builds each cone there), so the gap g is measured
// to it; with the ray's uv per unit depth r, the step to the cone's boundary is c * g / (c + r). The checks
// after the cone steps (relaxed cone's last step and halvings, the silhouette test) read the bilinear height.
//   Dummer's cones contain no relief: the ray never passes under the surface and closes in on it from above.
//   Relaxed cones may contain relief but no second crossing: the ray may step under the surface once, and a
//   binary search over that last step finds the crossing.
// Both stop early when the ray is within u_stop_gap (units of s) above a texel's top: Dummer's cones otherwise
// creep on towards a hit they never reach, spending every remaining step (all 24 at the defaults) on it.
// The march runs from the polygon (h = 1) down to depth s (h = 0), as the parallax family's (height convention).
#include "common/lighting.glsl"
#include "techniques/common/surface.glsl"
#include "techniques/common/uv_frame.glsl"
#include "techniques/common/output.glsl"
#include "techniques/common/mesh_varyings.glsl"
#include "techniques/common/parallax_ray.glsl"

#ifndef CONE_RELAXED
#define CONE_RELAXED 0
#endif
#ifndef RCONE_SECANT
#define RCONE_SECANT 0  // relaxed cones' refinement: 0 halvings (Policarpo & Oliveira), 1 one secant step (as POM)
#endif

layout(binding = RELIEF_TEX_CONE) uniform sampler2D cone_map;  // r: the texel's height, g: its cone ratio; GL_NEAREST, repeating

uniform int u_cone_steps;
uniform int u_refine_steps;
uniform float u_stop_gap;
uniform int u_step_downs;

void main() {
    ParallaxRay ray = parallax_ray();
    float ray_ratio = length(ray.uv_per_depth);  // uv per unit depth
    float d = 0.0, prev_d = 0.0;
    vec2 uv = fs_in.uv;
    for (int i = 0; i < u_cone_steps; ++i) {
        vec2 cone = texture(cone_map, uv).rg;
        g_fetches += 1;
        float gap = 1.0 - cone.r + g_bend * d * d - d;  // > 0: the ray is above the cone's apex
        if (gap <= u_stop_gap) break;
        float c = cone.g;
        prev_d = d;
        d = min(d + c * gap / (c + ray_ratio), 1.0);
        uv = fs_in.uv + ray.uv_per_depth * d;
        if (d >= 1.0) break;
    }
#if CONE_RELAXED
    // The last step may have passed under the surface, but only once: the crossing lies in it. A ray still
    // above the filtered surface takes one more step first, straight to the depth under it: its steps ran
    // out, or it stopped within the stop gap above its texel's top (the apex) but not at the bilinear height
    // there, which may lie up to half a texel away. Cone steps close in on a flat floor only geometrically
    // (each ends above its cone's apex, so never below a floor at the apex's level), and this step lands on
    // such a floor; under a floor that rises ahead it has passed the crossing, which the refinement finds;
    // above one that falls ahead it is still above, so up to u_step_downs such steps are taken (each after
    // the first reads where it lands); a ray above even after them ends there, short of the hit as POM's
    // layers may.
    float sd = surface_depth(uv, d);
#if RCONE_SECANT
    // The bracket's two ends with the ray's height over the surface at each (> 0 above, <= 0 under): the
    // reads just made and, where no step down was taken, one at the last cone step's start; then the
    // straight line between them, as POM's refinement.
    float lo = prev_d, hi = d, above_lo = 0.0, above_hi = sd - d;
    bool lo_read = false;
    for (int k = 0; k < u_step_downs && above_hi > 0.0; ++k) {
        lo = hi, above_lo = above_hi, lo_read = true;
        hi = min(sd, 1.0);
        sd = surface_depth(fs_in.uv + ray.uv_per_depth * hi, hi);
        above_hi = sd - hi;
    }
    if (!lo_read) above_lo = surface_depth(fs_in.uv + ray.uv_per_depth * lo, lo) - lo;
    float t = above_lo - above_hi > 1e-6 ? above_lo / (above_lo - above_hi) : 1.0;
    d = mix(lo, hi, clamp(t, 0.0, 1.0));
#else
    for (int k = 0; k < u_step_downs && sd - d > 0.0; ++k) {
        prev_d = d;
        d = min(sd, 1.0);
        if (k + 1 < u_step_downs) sd = surface_depth(fs_in.uv + ray.uv_per_depth * d, d);
    }
    float lo = prev_d, hi = d;
    for (int i = 0; i < u_refine_steps; ++i) {
        float mid = 0.5 * (lo + hi);
        if (mid >= surface_depth(fs_in.uv + ray.uv_per_depth * mid, mid)) hi = mid; else lo = mid;
    }
    d = hi;
#endif
    uv = fs_in.uv + ray.uv_per_depth * d;
#endif
#if PARALLAX_SILHOUETTE
    if (d >= 1.0 && surface_depth(uv, d) > 1.0) discard;  // the ray left the relief layer: beyond the silhouette
#endif
    shade_parallax_hit(ray, d, uv);
}
