#version 450 core
// Tessellation evaluation: interpolate the patch, move the point by the height convention.
#include "techniques/common/surface.glsl"

layout(triangles, equal_spacing, ccw) in;

in PatchVertex {
    vec3 world_position;
    vec3 normal;
    vec3 displacement_normal;
    vec2 uv;
    vec3 seam;
} te_in[];

out DisplacedData {
    vec3 world_position;
    vec3 base_position;
    vec3 normal;
    vec2 uv;
} te_out;


void main() {
    vec3 c = gl_TessCoord;
    precise vec3 base = c.x * te_in[0].world_position + c.y * te_in[1].world_position + c.z * te_in[2].world_position;
    precise vec3 own_normal = c.x * te_in[0].normal + c.y * te_in[1].normal + c.z * te_in[2].normal;
    vec3 n = normalize(own_normal);
    precise vec2 uv = c.x * te_in[0].uv + c.y * te_in[1].uv + c.z * te_in[2].uv;
    // Shared displacement normals and seam heights (subdivision_height, surface.glsl): the points on an edge depend only on the edge's two
    // vertices' data, which every vertex at a position shares, so patches on both sides of a seam agree.
    // precise: no fused multiply-adds, whose rounding depends on the corner order and so differs between the
    // two patches that share an edge (a sub-pixel crack along it).
    precise vec3 shared_normal = c.x * te_in[0].displacement_normal + c.y * te_in[1].displacement_normal +
                                 c.z * te_in[2].displacement_normal;
    vec3 d = displacement_direction(n, shared_normal);
    vec3 seam[3] = vec3[3](te_in[0].seam, te_in[1].seam, te_in[2].seam);
    float h = subdivision_height(uv, c, seam);
    precise vec3 displaced = displace_point(base, d, h, u_height_scale);
    te_out.world_position = displaced;
    te_out.base_position = base;
    te_out.normal = n;
    te_out.uv = uv;
    gl_Position = frame.view_projection * vec4(displaced, 1.0);
}
