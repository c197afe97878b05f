// SPDX-License-Identifier: MIT
#pragma once
// Tangent frames: the one implementation used by the renderer and by the baker, so a map baked by Relief
// decodes exactly on Relief's meshes.
#include "mesh/mesh.h"

namespace relief::mesh {

/// Per-vertex tangents with handedness sign, MikkTSpace-compatible: per-triangle tangents weighted by the
/// corner angle, projected onto the vertex normal's plane, sign from the bitangent's side. Needs normals
/// and UVs. Sets mesh.has_tangents.
void compute_tangents(Mesh& mesh);

}  // namespace relief::mesh
