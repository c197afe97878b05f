#version 450 core
// Passes one mesh vertex's frame in world space to debug_lines.geom, which draws it as short lines.
#include "common/shared_layout.h"

layout(location = RELIEF_ATTR_POSITION) in vec3 in_position;
layout(location = RELIEF_ATTR_NORMAL) in vec3 in_normal;
layout(location = RELIEF_ATTR_TANGENT) in vec4 in_tangent;

out VertexFrame {
    vec3 position;
    vec3 normal;
    vec4 tangent;
} vs_out;

void main() {
    vs_out.position = (object.model * vec4(in_position, 1.0)).xyz;
    vs_out.normal = normalize(mat3(object.normal_matrix) * in_normal);
    vs_out.tangent = vec4(normalize(mat3(object.model) * in_tangent.xyz), in_tangent.w);
    gl_Position = vec4(0.0);
}
