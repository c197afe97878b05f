// SPDX-License-Identifier: MIT
#include "mesh/mesh.h"

#include <limits>

namespace relief::mesh {

Bounds compute_bounds(const Mesh& mesh) {
    Bounds b;
    if (mesh.vertices.empty()) return b;
    b.min = glm::vec3(std::numeric_limits<float>::max());
    b.max = glm::vec3(-std::numeric_limits<float>::max());
    for (const Vertex& v : mesh.vertices) {
        b.min = glm::min(b.min, v.position);
        b.max = glm::max(b.max, v.position);
    }
    return b;
}

void compute_vertex_normals(Mesh& mesh) {
    std::vector<glm::vec3> sum(mesh.vertices.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        const glm::vec3 p0 = mesh.vertices[i0].position;
        // The unnormalised cross product weights each face by its area.
        const glm::vec3 n = glm::cross(mesh.vertices[i1].position - p0, mesh.vertices[i2].position - p0);
        sum[i0] += n;
        sum[i1] += n;
        sum[i2] += n;
    }
    for (size_t i = 0; i < sum.size(); ++i) {
        const float len = glm::length(sum[i]);
        mesh.vertices[i].normal = len > 0.0f ? sum[i] / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    mesh.has_normals = true;
}

}  // namespace relief::mesh
