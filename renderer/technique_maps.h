// SPDX-License-Identifier: MIT
#pragma once
// The maps the technique scene needs, made on the CPU: the brick height map and the tangent-space normal map
// come from the maps/ generators (maps/height_generators.h, maps/normal_maps.h) with the scene's settings;
// the object-space map is rasterised here because it needs the mesh.
#include "maps/image.h"
#include "mesh/mesh.h"

#include <glm/glm.hpp>

namespace relief::renderer {

/// One tile of running-bond bricks (maps::bricks: 4 rows of 2), `size` x `size`, h in [0,1]: brick tops near 1,
/// mortar at 0.2, bevelled edges (smooth gradients make quantisation banding visible). Tileable.
maps::ImageF make_brick_heights(int size);

/// Tangent-space normal map (OpenGL style, +Y = +v = towards row 0) by the seed's neighbour gradient
/// (maps::NormalMethod::Gradient, wrapping): n ~ (-k dh/du, -k dh/dv, 1), with dh/du per uv unit (one tile =
/// one uv unit) and k = s / (world units per uv unit). Encoded with maps/normal_encoding.h. RGB8.
maps::Image8 tangent_normals_from_heights(const maps::ImageF& heights, float strength);

/// Object-space normal map covering the mesh's whole UV range [0, uv_tiles] once: the mesh is rasterised in
/// UV space and each texel gets TBN * n_ts (per-vertex tangent frame, interpolated). Overlapping UVs (the
/// cube's faces) make the last triangle win, as the seed (5.4.4) warns. RGBA8, same encoding.
maps::Image8 bake_object_normals(const mesh::Mesh& mesh, const maps::Image8& tangent_normals, glm::vec2 uv_tiles);

}  // namespace relief::renderer
