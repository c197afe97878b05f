#version 450 core
// Tessellation's wire pass (techniques/common/wire.glsl): after the evaluation stage, every generated
// (displaced) triangle as it is, its corners numbered for the edge test.
#define WIRE_GEOMETRY_STAGE
#include "techniques/common/wire.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in DisplacedData {
    vec3 world_position;
    vec3 base_position;
    vec3 normal;
    vec2 uv;
} gs_in[];

void main() {
    for (int i = 0; i < 3; ++i) emit_wire_corner(gl_in[i].gl_Position, gs_in[i].uv, i);
    EndPrimitive();
}
