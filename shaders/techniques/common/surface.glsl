// The surface every technique models (common/height_convention.h: p' = p + n*s*(h-1)) and its maps:
// height sampling at the scene's quantisation, height gradients, uv frames from derivatives, and the normal
// of the displaced surface. Uniforms are set by TechniqueScene::bind_maps.
#include "common/shared_layout.h"
#include "common/height_convention.h"
#include "common/normal_encoding.glsl"

layout(binding = RELIEF_TEX_HEIGHT) uniform sampler2D height_map;
layout(binding = RELIEF_TEX_NORMAL) uniform sampler2D normal_map;
layout(binding = RELIEF_TEX_OBJECT_NORMAL) uniform sampler2D object_normal_map;

uniform int u_height_bits;    // 8, 16: R8/R16, hardware-filtered; 24, 32: packed RGB(A)8 (seed 3.2), filtered here

// The packed encodings get programs of their own (ShaderTechnique's ".packed" twins, chosen by the scene's
// height bits) rather than a branch on u_height_bits: llvmpipe pays for the untaken packed branch and its
// texel fetches on every height read, which made every march 2 to 4 times slower at 16 bits
// (docs/BENCHMARKS.md, "The packed-height branch").
#ifndef RELIEF_HEIGHT_PACKED
#define RELIEF_HEIGHT_PACKED 0
#endif
uniform vec2 u_height_size;   // texels of one tile
uniform vec2 u_uv_tiles;      // the height map repeats this often over the mesh's uv range
uniform float u_height_scale; // s, world units

float decode_packed_height(vec4 t) {
    vec4 b = round(t * 255.0);
    if (u_height_bits == 24) return dot(b.rgb, vec3(65536.0, 256.0, 1.0)) / 16777215.0;
    return dot(b, vec4(16777216.0, 65536.0, 256.0, 1.0)) / 4294967295.0;
}

float packed_texel(ivec2 i) {
    ivec2 size = ivec2(u_height_size);
    return decode_packed_height(texelFetch(height_map, ((i % size) + size) % size, 0));
}

// h in [0,1] at uv (tiles repeat), bilinear, level 0.
float height_at(vec2 uv) {
#if !RELIEF_HEIGHT_PACKED
    return textureLod(height_map, uv, 0.0).r;
#else
    vec2 x = uv * u_height_size - 0.5;
    vec2 f = fract(x);
    ivec2 i = ivec2(floor(x));
    float a = mix(packed_texel(i), packed_texel(i + ivec2(1, 0)), f.x);
    float b = mix(packed_texel(i + ivec2(0, 1)), packed_texel(i + ivec2(1, 1)), f.x);
    return mix(a, b, f.y);
#endif
}

// Displacement without cracks (mesh/displacement.h): the normal every vertex at a position shares (zero
// when the mesh has none: the vertex's own), and the height: the map's, blended towards the interpolated
// agreed heights by the seam weight (1 on UV seams), so both sides of a seam edge displace alike.
vec3 displacement_direction(vec3 own_normal, vec3 shared_normal) {
    return normalize(dot(shared_normal, shared_normal) > 0.0 ? shared_normal : own_normal);
}
float displacement_height(vec2 uv, vec2 seam) {
    return seam.x > 0.0 ? mix(height_at(uv), seam.y, seam.x) : height_at(uv);
}

// The height a point of the GPU's own subdivision (geometry shader, tessellation of a patch mesh) moves by:
// the agreed seam heights on a seam edge of the base triangle and at a seam corner, the height map everywhere
// else. bary: the point's weights on corners 0, 1, 2; seam[i]: corner i's (weight, agreed height, the
// triangle's seam edges as a float, bit k for the edge from corner k to k + 1: every corner of a patch mesh
// has them). Points on a base edge have one weight 0 (two at a corner; "0" within 1e-5: the tessellator may
// make the third weight as 1 - u - v, and its nonzero weights are at least 1/64), so both triangles of an
// edge choose alike and the surface stays closed; the relief fades to the seam heights within one of the
// subdivision's own triangles, as on the dense meshes made on the CPU. (Interpolating the seam weights over
// the base triangle instead flattened every triangle that touches a seam: all 12 of a textured box's.)
float subdivision_height(vec2 uv, vec3 bary, vec3 seam[3]) {
    bvec3 zero = lessThan(abs(bary), vec3(1e-5));
    int zeros = int(zero.x) + int(zero.y) + int(zero.z);
    if (zeros >= 2) {  // a corner: its own agreed height, which every triangle at the position shares
        int c = !zero.x ? 0 : !zero.y ? 1 : 2;
        return seam[c].x > 0.0 ? seam[c].y : height_at(uv);
    }
    if (zeros == 1) {  // on the edge opposite the corner whose weight is 0: edge k runs from k to k + 1
        int opposite = zero.x ? 0 : zero.y ? 1 : 2;
        uint k = uint((opposite + 1) % 3);
        if ((uint(seam[0].z + 0.5) & (1u << k)) != 0u) {
            precise float agreed = bary.x * seam[0].y + bary.y * seam[1].y + bary.z * seam[2].y;
            return agreed;
        }
    }
    return height_at(uv);
}

// (dh/du, dh/dv) per uv unit, central differences one texel apart (as the CPU normal map generator).
vec2 height_gradient(vec2 uv) {
    vec2 d = 1.0 / u_height_size;
    return vec2(height_at(uv + vec2(d.x, 0.0)) - height_at(uv - vec2(d.x, 0.0)),
                height_at(uv + vec2(0.0, d.y)) - height_at(uv - vec2(0.0, d.y))) / (2.0 * d);
}

// The normal of p' = p + n*s*(h-1) given the uv frame at p and the height gradient (the curvature term
// s*(h-1)*dn/du is left out: it is small for s much smaller than the radius of curvature).
vec3 displaced_normal(vec3 n, vec3 dpdu, vec3 dpdv, vec2 grad) {
    dpdu -= n * dot(n, dpdu);
    dpdv -= n * dot(n, dpdv);
    vec3 t = dpdu + n * (u_height_scale * grad.x);
    vec3 b = dpdv + n * (u_height_scale * grad.y);
    vec3 m = cross(t, b);
    float len = length(m);
    if (len < 1e-20) return n;
    m /= len;
    return dot(m, n) < 0.0 ? -m : m;
}
