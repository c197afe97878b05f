#version 450 core
// Geometry-shader displacement (seed 3.5.2): each input triangle is subdivided into u_gs_level^2 triangles
// and every new point moves along the interpolated normal by the height map, p' = p + n*s*(h-1).
// Output is limited by GL_MAX_GEOMETRY_TOTAL_OUTPUT_COMPONENTS (1024 on Mesa): 15 components per vertex,
// level <= 7 (63 vertices).
// GS_WIRE 1: the wire pass (techniques/common/wire.glsl): the same triangles with numbered corners and only the
// uv besides (9 components a vertex), for techniques/common/wire.frag.
#include "techniques/common/surface.glsl"
#ifndef GS_WIRE
#define GS_WIRE 0
#endif
#if GS_WIRE
#define WIRE_GEOMETRY_STAGE
#include "techniques/common/wire.glsl"
#endif

#define GS_MAX_LEVEL 7
layout(triangles) in;
layout(triangle_strip, max_vertices = 63) out;

in PatchData {
    vec3 world_position;
    vec3 normal;
    vec3 displacement_normal;
    vec2 uv;
    vec3 seam;
} gs_in[];

#if !GS_WIRE
out DisplacedData {
    vec3 world_position;
    vec3 base_position;
    vec3 normal;
    vec2 uv;
} gs_out;
#endif

uniform int u_gs_level;

// strip_vertex: the point's place in its triangle strip (the wire pass numbers the corners by it).
void emit_point(vec3 bary, int strip_vertex) {
    // precise: no fused multiply-adds, whose rounding depends on the corner order and so differs between the
    // two triangles that share an edge (a sub-pixel crack along it).
    precise vec3 base = bary.x * gs_in[0].world_position + bary.y * gs_in[1].world_position + bary.z * gs_in[2].world_position;
    precise vec3 own_normal = bary.x * gs_in[0].normal + bary.y * gs_in[1].normal + bary.z * gs_in[2].normal;
    vec3 n = normalize(own_normal);
    precise vec2 uv = bary.x * gs_in[0].uv + bary.y * gs_in[1].uv + bary.z * gs_in[2].uv;
    precise vec3 shared_normal = bary.x * gs_in[0].displacement_normal + bary.y * gs_in[1].displacement_normal +
                                 bary.z * gs_in[2].displacement_normal;
    vec3 d = displacement_direction(n, shared_normal);
    vec3 seam[3] = vec3[3](gs_in[0].seam, gs_in[1].seam, gs_in[2].seam);
    float h = subdivision_height(uv, bary, seam);
    precise vec3 displaced = displace_point(base, d, h, u_height_scale);
#if GS_WIRE
    emit_wire_corner(frame.view_projection * vec4(displaced, 1.0), uv, strip_vertex % 3);
#else
    gs_out.world_position = displaced;
    gs_out.base_position = base;
    gs_out.normal = n;
    gs_out.uv = uv;
    gl_Position = frame.view_projection * vec4(displaced, 1.0);
    EmitVertex();
#endif
}

void main() {
    int level = clamp(u_gs_level, 1, GS_MAX_LEVEL);
    float inv = 1.0 / float(level);
    // One triangle strip per row between barycentric z = row/level and (row+1)/level.
    for (int row = 0; row < level; ++row) {
        int count = level - row;  // points on the row's lower edge: count + 1; on its upper edge: count
        int strip_vertex = 0;
        // From the vertex-1 end to the vertex-0 end, so the first triangle keeps the input's winding.
        for (int i = count; i >= 0; --i) {
            emit_point(vec3(float(level - row - i), float(i), float(row)) * inv, strip_vertex++);
            if (i > 0) emit_point(vec3(float(level - row - i), float(i - 1), float(row + 1)) * inv, strip_vertex++);
        }
        EndPrimitive();
    }
}
