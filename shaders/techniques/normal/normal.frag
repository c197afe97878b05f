#version 450 core
// Tangent-space normal mapping. Variant NORMAL_BASIS 0 and 1: the vertex tangent attribute with handedness
// sign, B = w * cross(N, T) (0: per-vertex MikkTSpace-compatible tangents; 1: the mesh drawn unwelded with
// per-triangle tangents, mesh/tangents.h). 2: the seed's frame (2.2) taken literally: T and B of the triangle
// (from screen-space derivatives: the same per-triangle values as from its edges), N = T x B,
// Gram-Schmidt T' = T - (N.T)N, B' = B - (N.B)N - (T'.B)T'.
#include "common/lighting.glsl"
#include "techniques/common/surface.glsl"
#include "techniques/common/uv_frame.glsl"
#include "techniques/common/output.glsl"
#include "techniques/common/mesh_varyings.glsl"

#ifndef NORMAL_BASIS
#define NORMAL_BASIS 0
#endif
uniform float u_normal_strength;

void main() {
    vec3 nts = decode_normal(texture(normal_map, fs_in.uv).rgb);
    nts.xy *= u_normal_strength;
    vec3 t, b, n;
#if NORMAL_BASIS != 2
    {
        // MikkTSpace's per-pixel decode, exactly what the baker inverts (bake/map_baker.h): the interpolated
        // normal and tangent as they come, neither normalised nor orthogonalised, B = w * cross(N, T).
        n = fs_in.normal;
        t = fs_in.tangent.xyz;
        b = fs_in.tangent.w * cross(n, t);
    }
#else
    {
        vec3 dpdu, dpdv;
        uv_frame(fs_in.world_position, fs_in.uv, dpdu, dpdv);
        n = normalize(cross(dpdu, dpdv));
        t = normalize(dpdu - dot(n, dpdu) * n);
        b = normalize(dpdv - dot(n, dpdv) * n - dot(t, dpdv) * t);
    }
#endif
    vec3 m = normalize(nts.x * t + nts.y * b + nts.z * n);
    write_color(shade(m, fs_in.world_position, surface_albedo(fs_in.uv), 1.0), fs_in.uv);
}
