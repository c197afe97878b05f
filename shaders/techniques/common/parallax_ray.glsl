// The view ray in the relief layer, shared by the parallax family (techniques/parallax/parallax.frag) and
// cone stepping (techniques/cone/cone.frag): the uv frame at the fragment, the tangent-space ray (uv
// travelled per unit depth, depth in units of s from the polygon at h = 1 down to h = 0), the optional
// curvature bend (silhouette clipping), and the shading at the hit with optional self-shadowing.
// Needs lighting.glsl, surface.glsl, uv_frame.glsl, output.glsl and mesh_varyings.glsl included first.
#ifndef PARALLAX_SHADOWS
#define PARALLAX_SHADOWS 0
#endif
#ifndef PARALLAX_SILHOUETTE
#define PARALLAX_SILHOUETTE 0
#endif
// The fetch-count view (renderer/fetch_view.h): the pixel shows how many height and cone-map reads it made
// instead of its shading, and the surface-uv target carries the count. Counting changes no result.
#ifndef PARALLAX_FETCH_VIEW
#define PARALLAX_FETCH_VIEW 0
#endif
#include "techniques/common/fetch_view.h"

uniform int u_shadow_steps;

vec3 g_n = vec3(0.0, 0.0, 1.0), g_dpdu = vec3(1.0, 0.0, 0.0), g_dpdv = vec3(0.0, 1.0, 0.0);
mat2 g_inv_gram = mat2(1.0);
float g_bend = 0.0;  // depth (in units of s) the curved surface drops below the tangent plane per unit depth^2 marched

int g_fetches = 0;  // height and cone-map reads of this fragment (renderer/parallax_march.cpp counts alike)
float counted_height(vec2 uv) {
    g_fetches += 1;
    return height_at(uv);
}

// The fetch-count view's colour (linear, for write_color) of n reads.
vec3 fetch_view_color(int n) { return srgb_to_linear(fetch_ramp_srgb(float(n))); }

// A world direction's tangential part in uv units.
vec2 uv_of(vec3 d) { return g_inv_gram * vec2(dot(g_dpdu, d), dot(g_dpdv, d)); }

// Depth (units of s, 0 = polygon) of the relief under uv, at ray depth d (for the curvature term).
float surface_depth(vec2 uv, float d) { return 1.0 - counted_height(uv) + g_bend * d * d; }

struct ParallaxRay {
    vec3 p;             // the fragment on the polygon (world)
    vec3 dpdu, dpdv;    // the uv frame there
    vec3 dir;           // unit, eye -> surface
    float s;            // the height scale, world units
    float cos_view;
    vec2 uv_per_depth;  // uv travelled per unit depth (units of s)
};

ParallaxRay parallax_ray() {
    ParallaxRay r;
    r.p = fs_in.world_position;
    g_n = normalize(fs_in.normal);
    uv_frame(r.p, fs_in.uv, r.dpdu, r.dpdv);
    g_dpdu = r.dpdu - g_n * dot(g_n, r.dpdu);
    g_dpdv = r.dpdv - g_n * dot(g_n, r.dpdv);
    g_inv_gram = inverse(mat2(dot(g_dpdu, g_dpdu), dot(g_dpdu, g_dpdv), dot(g_dpdu, g_dpdv), dot(g_dpdv, g_dpdv)));
    r.s = max(u_height_scale, 1e-6);

    r.dir = -view_direction_at(r.p);  // eye -> surface
    r.cos_view = max(-dot(r.dir, g_n), 1e-3);
    r.uv_per_depth = uv_of(r.dir) * (r.s / r.cos_view);
    g_bend = 0.0;
#if PARALLAX_SILHOUETTE
    {
        float curvature = 0.5 * (length(dFdx(g_n)) / max(length(dFdx(r.p)), 1e-8) + length(dFdy(g_n)) / max(length(dFdy(r.p)), 1e-8));
        float dist_per_depth = length(r.dir + g_n * r.cos_view) * r.s / r.cos_view;  // tangential world distance per unit depth
        g_bend = 0.5 * curvature * dist_per_depth * dist_per_depth / r.s;
    }
#endif
    return r;
}

// Shades the hit at depth_hit (units of s) and uv, with self-shadowing when PARALLAX_SHADOWS.
void shade_parallax_hit(ParallaxRay r, float depth_hit, vec2 uv) {
    vec3 p_hit = r.p + r.dir * (depth_hit * r.s / r.cos_view);
    vec3 m = displaced_normal(g_n, r.dpdu, r.dpdv, height_gradient(uv));
    g_fetches += 4;  // height_gradient's central differences

    float shadow = 1.0;
    vec3 l = light_direction_at(p_hit);
    float cos_light = dot(l, g_n);
#if PARALLAX_SHADOWS
    // The shadow ray starts on the surface under the hit. The layer searches stop up to one layer below it
    // (steep parallax has no refinement), and a ray started there begins inside the relief: lit slopes came
    // out shadowed in bands, one per layer (acne). kShadowBias (units of s) is what the ray may dip under a
    // sample before it counts as blocked: the bilinear height field is not straight between two samples.
    const float kShadowBias = 0.01;
    float d0 = min(depth_hit, 1.0 - counted_height(uv));
    if (cos_light > 0.0 && d0 > 0.0) {
        vec2 uv_per_rise = uv_of(l) * (r.s / cos_light);  // uv travelled per unit of depth climbed
        int n_steps = max(u_shadow_steps, 1);
        for (int i = 1; i <= n_steps; ++i) {
            float dd = d0 * (1.0 - float(i) / float(n_steps));  // ray depth climbing to the polygon
            float occluder = 1.0 - counted_height(uv + uv_per_rise * (d0 - dd));
            shadow = min(shadow, clamp(1.0 - (dd - occluder - kShadowBias) * 12.0, 0.0, 1.0));
        }
    }
#endif
#if PARALLAX_FETCH_VIEW
    write_color(fetch_view_color(g_fetches), vec2(float(g_fetches), 0.0));
#else
    write_color(shade(m, p_hit, surface_albedo(uv), shadow), uv);
#endif
}
