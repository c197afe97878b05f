// SPDX-License-Identifier: MIT
// Shared between C++ and GLSL by construction: attribute locations, binding points and std140 blocks are
// written once here and included by both (C++: "shaders/common/shared_layout.h"; GLSL:
// #include "common/shared_layout.h"). std140 rules: only vec4/mat4 members, no bool, no bare vec3.
#ifdef __cplusplus
#pragma once
#include <glm/glm.hpp>
namespace relief::shader {
using mat4 = glm::mat4;
using vec4 = glm::vec4;
#define RELIEF_BLOCK(Name, Binding) struct alignas(16) Name
#define RELIEF_INSTANCE(name)
#else
#define RELIEF_BLOCK(Name, Binding) layout(std140, binding = Binding) uniform Name
#define RELIEF_INSTANCE(name) name
#endif

#define RELIEF_ATTR_POSITION 0
#define RELIEF_ATTR_NORMAL 1
#define RELIEF_ATTR_UV 2
#define RELIEF_ATTR_TANGENT 3
#define RELIEF_ATTR_DISPLACEMENT_NORMAL 4  // mesh::DisplacementVertex, a second buffer; (0,0,0) when absent
#define RELIEF_ATTR_SEAM_HEIGHT 5  // (seam weight, seam height, patch meshes: the triangle's seam edges); 0 when absent

#define RELIEF_UBO_FRAME 0
#define RELIEF_UBO_OBJECT 1

#define RELIEF_TEX_HEIGHT 0
#define RELIEF_TEX_NORMAL 1
#define RELIEF_TEX_ALBEDO 2
#define RELIEF_TEX_OBJECT_NORMAL 3
#define RELIEF_TEX_CONE 4  // cone ratios: Dummer's or the relaxed ones, whichever the technique needs
#define RELIEF_TEX_SHADOW 5  // the ground truth's shadow map (renderer/techniques/truth/truth.cpp)

RELIEF_BLOCK(FrameUniforms, RELIEF_UBO_FRAME) {
    mat4 view;
    mat4 projection;
    mat4 view_projection;
    vec4 camera_position;  // w = 1: xyz is the world-space eye; w = 0 (orthographic): xyz is the unit direction towards the eye
    vec4 light_vector;     // w = 0: xyz is the unit direction towards a directional light; w = 1: xyz is a point light's position
    vec4 light_color;      // rgb: linear radiance times intensity
    vec4 ambient;          // rgb: linear ambient term
    vec4 material;         // x: specular strength, y: shininess exponent, z: 1 = classic Phong (reflect), 0 = Blinn-Phong
    vec4 viewport;         // xy: target size in pixels
} RELIEF_INSTANCE(frame);

RELIEF_BLOCK(ObjectUniforms, RELIEF_UBO_OBJECT) {
    mat4 model;
    mat4 normal_matrix;  // inverse transpose of model (upper 3x3 used)
    vec4 base_color;     // rgb: linear albedo
    vec4 maps;           // x: 1 if an albedo map is bound (the height scale s is the uniform u_height_scale, set per program)
} RELIEF_INSTANCE(object);

#ifdef __cplusplus
static_assert(sizeof(FrameUniforms) == 3 * 64 + 6 * 16, "FrameUniforms must match std140");
static_assert(sizeof(ObjectUniforms) == 2 * 64 + 2 * 16, "ObjectUniforms must match std140");
}  // namespace relief::shader
#endif
