// SPDX-License-Identifier: MIT
#pragma once
// What displacement moves a vertex by, kept beside the shading normal so that displaced geometry stays
// closed where a mesh splits its vertices (hard edges, UV seams):
//  - one displacement normal per position: the corner-angle-weighted average of the normals of every corner
//    that shares the position, so the copies of a split vertex move the same way;
//  - one height per seam position: where the corners at a position disagree on the height map's UV (not by
//    whole tiles: the map repeats), their heights are averaged and that value replaces the sampled one, and
//    points between two seam vertices interpolate it, so both sides of a seam edge lie on one curve.
// The trade-off (docs/ARCHITECTURE.md, "Displacement without cracks"): edges and corners move along a blend
// of their faces' normals (a cube's edges are bevelled by s, not torn apart), and within one triangle of a UV
// seam the relief fades to the interpolated seam heights instead of the texture's.
#include "mesh/mesh.h"

#include <functional>

namespace relief::mesh {

/// Vertices grouped by position (within `tolerance`, absolute): group id per vertex, ids 0..count-1.
std::vector<std::uint32_t> position_groups(const Mesh& mesh, float tolerance, std::uint32_t* count = nullptr);

/// The displacement data of `mesh` for a height map sampled by `height(uv)` that repeats every 1 uv unit.
/// Positions closer than 1e-5 of the mesh's bounding-box diagonal count as one.
std::vector<DisplacementVertex> displacement_frames(const Mesh& mesh, const std::function<float(glm::vec2)>& height);

/// Per triangle, bit k: the edge from corner k to corner k + 1 is a UV seam (its two triangles map it
/// differently, other than by one whole-tile shift), the edges on which displacement_frames' seam heights
/// hold. A subdivision made on the GPU uses them there and the height map everywhere else, as the dense
/// meshes made on the CPU do (their seam vertices lie on these edges only); interpolating the seam weights
/// over the whole triangle instead would flatten every triangle that touches a seam.
std::vector<std::uint32_t> seam_edge_masks(const Mesh& mesh);

}  // namespace relief::mesh
