// SPDX-License-Identifier: MIT
#pragma once
// Refinement where a quantity carried by the vertices (the displacement height) bends faster than the mesh
// resolves it: edges are split at their midpoints, crack-free, on top of a subdivision (the ground truth's
// uniform-density mesh, renderer/techniques/truth/). CPU only.
#include "mesh/mesh.h"

#include <cstdint>
#include <functional>

namespace relief::mesh {

/// The quantity refined on: its value at a vertex (the displacement height: the height map at the vertex's uv,
/// or the agreed seam height its DisplacementVertex blends towards). A mesh without displacement data passes a
/// zero DisplacementVertex. Called from several threads at once.
using VertexField = std::function<float(const Vertex&, const DisplacementVertex&)>;

struct EdgeRefineOptions {
    int max_rounds = 0;  ///< rounds of splitting; each splits every edge that still deviates
    /// An edge is split when |field(midpoint) - (field(a) + field(b)) / 2| exceeds this, the midpoint being the
    /// point a split inserts (interpolate_vertex / interpolate_displacement at weights 1/2, 1/2).
    float tolerance = 0.0f;
    /// Whether a mesh of this many triangles and vertices is allowed: a round whose result would not be is not
    /// made, and refinement stops there (EdgeRefineReport::stopped_by_budget). Empty: always.
    std::function<bool(std::uint64_t triangles, std::uint64_t vertices)> fits;
};

struct EdgeRefineReport {
    int rounds = 0;                  ///< rounds made (splitting something)
    std::uint64_t edges_split = 0;   ///< edges by position split, over all rounds
    bool stopped_by_budget = false;  ///< a round was wanted and refused by `fits`
    /// The refused round's mesh size (0 unless stopped_by_budget).
    std::uint64_t refused_triangles = 0, refused_vertices = 0;
};

/// Splits, round after round, the edges along which `field` deviates from linear by more than the tolerance.
/// Edges are decided by position (as triangle_edges: positions within 1e-5 of the bounding-box diagonal are one),
/// so both sides of a UV seam or a hard edge split alike and no T-junction forms; a triangle with 1, 2 or 3 split
/// edges becomes 2, 3 (the quad cut along its shorter diagonal) or 4 triangles, winding kept. A midpoint gets
/// every attribute and the displacement data interpolated linearly (interpolate_vertex / _displacement), so the
/// refined mesh lies on the surface the unrefined one stands for; the two copies of a seam vertex are split
/// apart, each from its own side's end points. A round evaluates only the triangles the previous round made
/// (every other edge was evaluated already and its end points have not changed). Deterministic.
/// `positions`: one position id per vertex when the caller has them (subdivide_adaptive's), else they are found
/// (position_groups, the costliest step on a mesh of millions).
EdgeRefineReport refine_edges(Mesh& m, const VertexField& field, const EdgeRefineOptions& options,
                              std::vector<std::uint32_t> positions = {});

}  // namespace relief::mesh
