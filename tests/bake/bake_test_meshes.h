// SPDX-License-Identifier: MIT
#pragma once
// Small analytic meshes for the bake tests.
#include "mesh/mesh.h"
#include "mesh/primitives.h"

#include <cmath>

namespace relief::test {

/// Open square pyramid: base side 2 at y = 0 centred on the origin, apex (0, 1, 0). Height above
/// (x, z) is 1 - max(|x|, |z|).
inline mesh::Mesh make_pyramid() {
    mesh::Mesh m;
    const glm::vec3 apex(0, 1, 0);
    const glm::vec3 base[4] = {{-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}};
    for (int i = 0; i < 4; ++i) {
        const glm::vec3 a = base[i], b = base[(i + 1) % 4];
        const glm::vec3 n = glm::normalize(glm::cross(b - a, apex - a));
        for (glm::vec3 p : {a, b, apex}) {
            mesh::Vertex v;
            v.position = p;
            v.normal = n;
            v.uv = glm::vec2(0.5f * (p.x + 1.0f), 0.5f * (1.0f - p.z));
            m.vertices.push_back(v);
        }
        const auto k = std::uint32_t(i * 3);
        m.indices.insert(m.indices.end(), {k, k + 1, k + 2});
    }
    m.has_normals = m.has_uvs = true;
    return m;
}

/// Upper half of a UV sphere of radius 1 (y >= 0): height above (x, z) is sqrt(1 - x^2 - z^2).
inline mesh::Mesh make_hemisphere(int segments = 96, int rings = 48) {
    mesh::Mesh s = mesh::make_uv_sphere(1.0f, segments, rings);
    mesh::Mesh m = s;
    m.indices.clear();
    for (size_t t = 0; t < s.indices.size(); t += 3) {
        bool upper = true;
        for (int k = 0; k < 3; ++k) upper &= s.vertices[s.indices[t + size_t(k)]].position.y >= -1e-6f;
        if (upper) m.indices.insert(m.indices.end(), {s.indices[t], s.indices[t + 1], s.indices[t + 2]});
    }
    return m;
}

/// A plane (make_plane) whose vertices are displaced to y = f(x, z), with exact normals from the gradient.
template <class F, class G>
mesh::Mesh displaced_plane(int subdivisions, F height, G gradient) {
    mesh::Mesh m = mesh::make_plane(2.0f, subdivisions);
    for (mesh::Vertex& v : m.vertices) {
        const glm::vec2 grad = gradient(v.position.x, v.position.z);
        v.position.y = height(v.position.x, v.position.z);
        v.normal = glm::normalize(glm::vec3(-grad.x, 1.0f, -grad.y));
    }
    return m;
}

}  // namespace relief::test
