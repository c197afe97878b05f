#version 450 core
// Vertex stage of the geometry-shader and tessellation displacement: world position, shading normal, uv and
// the displacement data (mesh::DisplacementVertex) for the stage that makes the new points.
#include "common/shared_layout.h"

layout(location = RELIEF_ATTR_POSITION) in vec3 in_position;
layout(location = RELIEF_ATTR_NORMAL) in vec3 in_normal;
layout(location = RELIEF_ATTR_UV) in vec2 in_uv;
layout(location = RELIEF_ATTR_DISPLACEMENT_NORMAL) in vec3 in_displacement_normal;
layout(location = RELIEF_ATTR_SEAM_HEIGHT) in vec3 in_seam;

out PatchData {
    vec3 world_position;
    vec3 normal;
    vec3 displacement_normal;  // zero: the mesh has none (use normal)
    vec2 uv;
    vec3 seam;                 // (weight, agreed height, the triangle's seam edges: make_patch_mesh)
} vs_out;

void main() {
    vec4 world = object.model * vec4(in_position, 1.0);
    vs_out.world_position = world.xyz;
    vs_out.normal = mat3(object.normal_matrix) * in_normal;
    vs_out.displacement_normal = mat3(object.normal_matrix) * in_displacement_normal;
    vs_out.uv = in_uv;
    vs_out.seam = in_seam;
    gl_Position = frame.view_projection * world;
}
