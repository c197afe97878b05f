#version 450 core
// Height-map bump mapping as the seed (3.5.1) describes it: neighbour differences H = right - left and
// V = up - down, X = (2*texel, 0, H), Y = (0, 2*texel, V), Nh = normalize(X x Y), N = normalize(N_interp + Nh)
// in tangent space (per-vertex tangent frame). The seed counts in 8-bit levels and texels; here X, Y are in
// world units (texel size from the uv frame, heights times s) so it models the same surface as the others.
// Variant BUMP_COMBINE 0: the seed's sum (halves the tilt); 1: use Nh alone (the tilt of the surface itself).
#include "common/lighting.glsl"
#include "techniques/common/surface.glsl"
#include "techniques/common/uv_frame.glsl"
#include "techniques/common/output.glsl"
#include "techniques/common/mesh_varyings.glsl"

uniform float u_bump_strength;
#ifndef BUMP_COMBINE
#define BUMP_COMBINE 0
#endif

void main() {
    vec3 n = normalize(fs_in.normal);
    vec3 t = normalize(fs_in.tangent.xyz - n * dot(n, fs_in.tangent.xyz));
    vec3 b = fs_in.tangent.w * cross(n, t);
    vec3 dpdu, dpdv;
    uv_frame(fs_in.world_position, fs_in.uv, dpdu, dpdv);
    vec2 texel = 1.0 / u_height_size;
    vec2 uv = fs_in.uv;
    float k = u_bump_strength * u_height_scale;
    float H = (height_at(uv + vec2(texel.x, 0.0)) - height_at(uv - vec2(texel.x, 0.0))) * k;
    float V = (height_at(uv + vec2(0.0, texel.y)) - height_at(uv - vec2(0.0, texel.y))) * k;
    vec3 X = vec3(2.0 * texel.x * length(dpdu), 0.0, H);
    vec3 Y = vec3(0.0, 2.0 * texel.y * length(dpdv), V);
    vec3 nh = normalize(cross(X, Y));
#if BUMP_COMBINE == 0
    vec3 nts = normalize(vec3(0.0, 0.0, 1.0) + nh);
#else
    vec3 nts = nh;
#endif
    vec3 m = normalize(nts.x * t + nts.y * b + nts.z * n);
    write_color(shade(m, fs_in.world_position, surface_albedo(fs_in.uv), 1.0), fs_in.uv);
}
