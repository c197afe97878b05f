#version 450 core
// Vertex-shader displacement: every vertex of a densely subdivided mesh moves by the height convention.
// The mesh must be dense, since nothing between vertices is displaced.
#include "techniques/common/surface.glsl"

layout(location = RELIEF_ATTR_POSITION) in vec3 in_position;
layout(location = RELIEF_ATTR_NORMAL) in vec3 in_normal;
layout(location = RELIEF_ATTR_UV) in vec2 in_uv;
layout(location = RELIEF_ATTR_DISPLACEMENT_NORMAL) in vec3 in_displacement_normal;
layout(location = RELIEF_ATTR_SEAM_HEIGHT) in vec2 in_seam;

out DisplacedData {
    vec3 world_position;
    vec3 base_position;
    vec3 normal;
    vec2 uv;
} vs_out;

void main() {
    vec3 base = (object.model * vec4(in_position, 1.0)).xyz;
    vec3 n = normalize(mat3(object.normal_matrix) * in_normal);
    vec3 d = displacement_direction(n, mat3(object.normal_matrix) * in_displacement_normal);
    vec3 displaced = displace_point(base, d, displacement_height(in_uv, in_seam), u_height_scale);
    vs_out.world_position = displaced;
    vs_out.base_position = base;
    vs_out.normal = n;
    vs_out.uv = in_uv;
    gl_Position = frame.view_projection * vec4(displaced, 1.0);
}
