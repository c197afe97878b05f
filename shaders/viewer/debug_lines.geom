#version 450 core
// Normals (blue), tangents (red) and bitangents (green; B = w * cross(N, T), the MikkTSpace convention of
// mesh/mesh.h) as lines from each vertex. line_mask: bit 0 normals, bit 1 tangents, bit 2 bitangents.
#include "common/shared_layout.h"

layout(points) in;
layout(line_strip, max_vertices = 6) out;

in VertexFrame {
    vec3 position;
    vec3 normal;
    vec4 tangent;
} gs_in[];

layout(location = 0) uniform int line_mask;
layout(location = 1) uniform float line_length;

out vec3 line_color;

void emit_line(vec3 from, vec3 direction, vec3 color) {
    line_color = color;
    gl_Position = frame.view_projection * vec4(from, 1.0);
    EmitVertex();
    line_color = color;
    gl_Position = frame.view_projection * vec4(from + direction * line_length, 1.0);
    EmitVertex();
    EndPrimitive();
}

void main() {
    vec3 p = gs_in[0].position;
    vec3 n = gs_in[0].normal;
    vec3 t = gs_in[0].tangent.xyz;
    if ((line_mask & 1) != 0) emit_line(p, n, vec3(0.2, 0.4, 1.0));
    if ((line_mask & 2) != 0) emit_line(p, t, vec3(1.0, 0.2, 0.2));
    if ((line_mask & 4) != 0) emit_line(p, gs_in[0].tangent.w * cross(n, t), vec3(0.2, 1.0, 0.2));
}
