// SPDX-License-Identifier: MIT
#pragma once
// The ground truth's CPU geometry and its sampling plan, exposed for tests, the benchmark and the comparison.
#include "mesh/mesh.h"
#include "mesh/subdivision.h"
#include "renderer/technique_scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace relief::renderer {

/// How finely the truth samples the height map (truth.texels_per_vertex, .min_triangles, .memory_mb): each
/// triangle of the scene mesh gets a subdivision level from its own area in height texels (UV area x texels
/// per UV unit), so the whole surface gets about one vertex per `texels_per_vertex` texels whatever the input's
/// triangle count; the level is raised until the mesh has min_triangles (a comparison's finest displacement
/// pane), then lowered until it fits the memory budget and the pane triangle budget (renderer/pane_budget.h).
struct TruthSampling {
    double texels = 0;                   ///< height texels over the surface (the repeats counted)
    double texels_per_vertex_asked = 1;  ///< truth.texels_per_vertex
    double texels_per_vertex = 1;        ///< texels / vertices of the mesh made
    std::uint64_t triangles = 0, vertices = 0;
    std::uint64_t bytes = 0;  ///< the mesh's CPU size while it is made (vertices with displacement data, indices)
    std::uint64_t memory_budget = 0;  ///< bytes, from truth.memory_mb
    std::string bound;                ///< what made it coarser than asked ("memory budget 256 MB"), or ""
    std::vector<int> levels;          ///< per scene triangle (mesh::subdivide_adaptive)
    mesh::TriangleEdges edges;        ///< the scene mesh's edges by position
    /// The refinement where the height bends (truth.refine_tolerance, .refine_rounds; mesh::refine_edges), made
    /// on the uniform subdivision within what the budgets leave: its triangles, the rounds made and the edges
    /// split. The counts above include it once make_truth_mesh has made the mesh.
    std::uint64_t uniform_triangles = 0;
    int refine_rounds = 0;
    std::uint64_t refined_edges = 0;
    bool refinement_bound = false;  ///< `bound` stopped the refinement (not the uniform subdivision)
};
/// The uniform part of the plan: levels and budgets, its counts those of the subdivision before refinement
/// (cheap: nothing is made). make_truth_mesh reports the mesh made.
TruthSampling plan_truth_sampling(const TechniqueSceneData& scene, const ParamValues& truth_values);
/// Bytes per vertex and per triangle TruthSampling::bytes counts.
inline constexpr std::uint64_t kTruthBytesPerVertex = sizeof(mesh::Vertex) + sizeof(mesh::DisplacementVertex);
inline constexpr std::uint64_t kTruthBytesPerTriangle = 3 * sizeof(std::uint32_t);

/// The label note: "2.10M tris, 1.00 texel/vertex", plus "; refined x2: +8% tris" when the refinement split
/// edges and "; memory budget 256 MB binds" (or "... stops refining") when a budget does (the label shows each
/// "; " part on a line of its own).
std::string truth_sampling_note(const TruthSampling& plan);

/// The ground truth's mesh and how it sampled the height map (the counts of this mesh).
struct TruthMesh {
    mesh::Mesh mesh;
    TruthSampling sampling;
};
/// The scene mesh subdivided as `truth_values` plan (plan_truth_sampling), refined where the height bends
/// (mesh::refine_edges on the scene's displacement heights, before any vertex moves), every vertex moved by
/// the height convention (shaders/common/height_convention.h) with the scene's heights along the shared
/// displacement normals, and vertex normals recomputed from the displaced triangles.
TruthMesh make_truth_mesh(const TechniqueSceneData& scene, const ParamValues& truth_values);
/// How many truth meshes make_truth_mesh has made in this process (any thread): the viewer's tests count the
/// meshes a start-up makes with it.
std::uint64_t truth_meshes_made();
inline mesh::Mesh make_displaced_truth_mesh(const TechniqueSceneData& scene, const ParamValues& truth_values) {
    return make_truth_mesh(scene, truth_values).mesh;
}
inline mesh::Mesh make_displaced_truth_mesh(const TechniqueScene& scene, const ParamValues& truth_values) {
    return make_displaced_truth_mesh(scene.data(), truth_values);
}

/// The truth's values for a comparison whose other panes draw `finest_triangles` at most (their triangle
/// estimates): min_triangles raised to it, so the truth is at least as fine as any displacement pane.
ParamValues truth_values_at_least(const ParamValues& truth_values, std::uint64_t finest_triangles);

}  // namespace relief::renderer
