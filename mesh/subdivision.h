// SPDX-License-Identifier: MIT
#pragma once
// Mesh refinement and measures the technique scenes build on (CPU only): the welded, Phong-curved
// subdivision that dense meshes and the ground truth displace, the mirrored-UV plane, the world size of a UV unit.
#include "mesh/mesh.h"

namespace relief::mesh {

/// Each triangle becomes n² on a barycentric grid (positions Phong-tessellated, attributes interpolated). Points
/// on an original edge are keyed by the edge's vertex indices, so triangles sharing an edge share its new
/// vertices (welded where the input is) and displacement opens no cracks. n <= 1: a copy.
Mesh subdivide_triangles(const Mesh& in, int n);

/// The plane with u mirrored on every triangle right of x = 0 (vertices duplicated), so the right half has
/// tangent.w = -1 (the built-in "mirrored-plane": a test of mirrored tangent frames).
Mesh mirror_right_half(const Mesh& plane);

/// World units per UV unit: sqrt(3D area / UV area) over the mesh (1 when either area is 0).
float uv_world_scale(const Mesh& m);

}  // namespace relief::mesh
