// SPDX-License-Identifier: MIT
#pragma once
// Procedural meshes with normals, UVs and tangents. All are right-handed, y up, counter-clockwise front
// faces, with u along the tangent and v along the bitangent (tangent.w = +1 everywhere), so that a
// tangent-space normal map with +Y green decodes the same on every primitive.
#include "mesh/mesh.h"

#include <string>
#include <string_view>
#include <vector>

namespace relief::mesh {

/// Square in the XZ plane at y = 0, normal +Y, side `size`; u runs along +X, v along -Z.
/// `subdivisions` quads per side.
Mesh make_plane(float size = 2.0f, int subdivisions = 1, glm::vec2 uv_scale = glm::vec2(1.0f));
/// UV sphere: u is longitude (0 at +Z, increasing towards +X), v is latitude (0 at the south pole).
Mesh make_uv_sphere(float radius = 1.0f, int segments = 64, int rings = 32, glm::vec2 uv_scale = glm::vec2(1.0f));
/// Axis-aligned cube of side `size`; each face has its own UVs covering [0,1]² and `subdivisions` quads per side.
Mesh make_cube(float size = 1.6f, int subdivisions = 1, glm::vec2 uv_scale = glm::vec2(1.0f));
/// Torus around the Y axis: u runs around the ring, v around the tube.
Mesh make_torus(float major_radius = 0.8f, float minor_radius = 0.35f, int segments = 96, int sides = 48,
                glm::vec2 uv_scale = glm::vec2(1.0f));

/// The built-in scene meshes by name ("plane", "sphere", "cube", "torus"), at a density suited to
/// interactive shading; `density` multiplies the subdivision counts (for ground-truth tessellation).
Mesh make_builtin(std::string_view name, int density = 1);
std::vector<std::string> builtin_mesh_names();

}  // namespace relief::mesh
