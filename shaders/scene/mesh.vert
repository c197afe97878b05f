#version 450 core
// Transforms a mesh vertex to world and clip space and passes the tangent frame on.
#include "common/shared_layout.h"

layout(location = RELIEF_ATTR_POSITION) in vec3 in_position;
layout(location = RELIEF_ATTR_NORMAL) in vec3 in_normal;
layout(location = RELIEF_ATTR_UV) in vec2 in_uv;
layout(location = RELIEF_ATTR_TANGENT) in vec4 in_tangent;

out VertexData {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
    vec4 tangent;
} vs_out;

void main() {
    vec4 world = object.model * vec4(in_position, 1.0);
    vs_out.world_position = world.xyz;
    vs_out.normal = mat3(object.normal_matrix) * in_normal;
    vs_out.uv = in_uv;
    vs_out.tangent = vec4(mat3(object.model) * in_tangent.xyz, in_tangent.w);
    gl_Position = frame.view_projection * world;
}
