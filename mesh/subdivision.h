// SPDX-License-Identifier: MIT
#pragma once
// Mesh refinement and measures the technique scenes build on (CPU only): the welded, linear subdivision
// that dense meshes and the ground truth displace (displacement data interpolated, as the GPU's own), the mirrored-UV
// plane, the world size of a UV unit.
#include "mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace relief::mesh {

/// The point with barycentric weights (wa, wb, wc) of vertices a, b, c of `m`: position, normal, uv and tangent
/// interpolated linearly (directions renormalised), as every subdivision here and the GPU's own make their points.
Vertex interpolate_vertex(const Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, float wa, float wb,
                          float wc);
/// The same point's displacement data (m.displacement must be there): normal interpolated and renormalised (zero
/// stays zero), seam weight and seam height interpolated linearly.
DisplacementVertex interpolate_displacement(const Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, float wa,
                                            float wb, float wc);

/// Each triangle becomes n² on a barycentric grid (positions and attributes interpolated linearly, displacement data
/// too). Points on an original edge are keyed by the edge's vertex indices, so triangles sharing an edge share its new
/// vertices (welded where the input is) and displacement opens no cracks. n <= 1: a copy.
Mesh subdivide_triangles(const Mesh& in, int n);

/// The edges of a mesh's triangles by position (not by vertex index), so the two sides of a UV seam or a hard
/// edge are one edge: edge_of[3 * t + k] is the edge from corner k to corner k + 1 of triangle t.
struct TriangleEdges {
    std::vector<std::uint32_t> edge_of;
    std::uint32_t edge_count = 0;
    std::vector<std::uint32_t> position_of;  ///< per vertex: its position's id (mesh::position_groups)
};
/// Positions closer than 1e-5 of the bounding-box diagonal count as one (as mesh/displacement.h does).
TriangleEdges triangle_edges(const Mesh& m);

/// Each edge's level for subdivide_adaptive: the largest of `levels` (one per triangle) over the triangles
/// that share it, so both sides of every edge are split alike.
std::vector<int> edge_levels(const TriangleEdges& edges, const std::vector<int>& levels);

/// What subdivide_adaptive makes of these levels, without making it (vertices counted once per position edge).
struct AdaptiveCount {
    std::uint64_t triangles = 0, vertices = 0;
};
AdaptiveCount count_adaptive(const Mesh& in, const TriangleEdges& edges, const std::vector<int>& levels);

/// Triangle t becomes a barycentric grid of level levels[t] inside (as subdivide_triangles), stitched to its three
/// edges, each split into edge_levels(...) equal parts. Neighbours split a shared edge alike whatever their own levels,
/// so the result has no T-junctions and displacement opens no cracks; a triangle whose level and edge levels are all 1
/// stays as it is. With equal levels everywhere it has the same triangle count as subdivide_triangles (n² per
/// triangle). `positions`, when given, gets one position id per vertex of the result, the grouping
/// position_groups would find (the copies of a seam or hard-edge vertex share one) without searching for it.
Mesh subdivide_adaptive(const Mesh& in, const TriangleEdges& edges, const std::vector<int>& levels,
                        std::vector<std::uint32_t>* positions = nullptr);

/// The plane with u mirrored on every triangle right of x = 0 (vertices duplicated), so the right half has
/// tangent.w = -1 (the built-in "mirrored-plane": a test of mirrored tangent frames).
Mesh mirror_right_half(const Mesh& plane);

/// World units per UV unit: sqrt(3D area / UV area) over the mesh (1 when either area is 0).
float uv_world_scale(const Mesh& m);

}  // namespace relief::mesh
