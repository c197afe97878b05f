// SPDX-License-Identifier: MIT
#pragma once
// Whether a mesh's UV layout maps every surface point to its own place in the texture: what an object-space
// normal map needs (a tangent-space map tolerates shared and mirrored UVs; an object-space map cannot hold two
// directions in one texel).
#include "mesh/mesh.h"

#include <optional>
#include <string>

namespace relief::mesh {

struct UvCoverage {
    double overlap_share = 0;   ///< share of the covered cells that two or more triangles cover
    double mirrored_share = 0;  ///< share of the UV area wound against the majority (mirrored)
    double covered_share = 0;   ///< share of the cells of [0, tiles] that some triangle covers
};

/// Rasterises the UV triangles (texel centres of a grid of `cells_per_unit` per uv unit over [0, tiles]).
UvCoverage uv_coverage(const Mesh& mesh, glm::vec2 tiles, int cells_per_unit = 64);

/// Why an object-space map cannot be right on this mesh ("its UVs overlap: 83% of the covered UV area is
/// shared"), or nothing. No UVs, overlap or mirroring above 1% are reasons.
std::optional<std::string> object_space_uv_problem(const Mesh& mesh, glm::vec2 tiles);

}  // namespace relief::mesh
