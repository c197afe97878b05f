// SPDX-License-Identifier: MIT
#pragma once
// The ground truth's CPU geometry, exposed for tests and the benchmark.
#include "mesh/mesh.h"
#include "renderer/technique_scene.h"

namespace relief::renderer {

/// The scene mesh subdivided `density` times, every vertex moved by the height convention
/// (shaders/common/height_convention.h) with the scene's heights, and vertex normals recomputed from the
/// displaced triangles.
mesh::Mesh make_displaced_truth_mesh(const TechniqueSceneData& scene, int density);
inline mesh::Mesh make_displaced_truth_mesh(const TechniqueScene& scene, int density) {
    return make_displaced_truth_mesh(scene.data(), density);
}

}  // namespace relief::renderer
