#version 450 core
// The basis diagnostic (renderer/basis_angle.h): one vertex per triangle corner with both tangent frames.
#include "common/shared_layout.h"

layout(location = RELIEF_ATTR_POSITION) in vec3 in_position;
layout(location = RELIEF_ATTR_NORMAL) in vec3 in_normal;
layout(location = RELIEF_ATTR_TANGENT) in vec4 in_tangent_a;  // the mesh's own (MikkTSpace)
layout(location = 4) in vec4 in_tangent_b;                     // the seed's per-triangle one

out BasisData {
    vec3 normal;
    vec4 tangent_a;
    vec4 tangent_b;
} vs_out;

void main() {
    vec4 world = object.model * vec4(in_position, 1.0);
    vs_out.normal = mat3(object.normal_matrix) * in_normal;
    vs_out.tangent_a = vec4(mat3(object.model) * in_tangent_a.xyz, in_tangent_a.w);
    vs_out.tangent_b = vec4(mat3(object.model) * in_tangent_b.xyz, in_tangent_b.w);
    gl_Position = frame.view_projection * world;
}
