// SPDX-License-Identifier: MIT
#include "mesh/tangents.h"

#include <cmath>

namespace relief::mesh {

void compute_tangents(Mesh& mesh) {
    const size_t n = mesh.vertices.size();
    std::vector<glm::vec3> tan(n, glm::vec3(0.0f)), bit(n, glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t idx[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const Vertex& a = mesh.vertices[idx[0]];
        const Vertex& b = mesh.vertices[idx[1]];
        const Vertex& c = mesh.vertices[idx[2]];
        const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-20f) continue;  // degenerate UVs: contributes nothing
        const float r = 1.0f / det;
        const glm::vec3 ft = (e1 * d2.y - e2 * d1.y) * r;
        const glm::vec3 fb = (e2 * d1.x - e1 * d2.x) * r;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = mesh.vertices[idx[k]].position;
            const glm::vec3 u = mesh.vertices[idx[(k + 1) % 3]].position - p;
            const glm::vec3 v = mesh.vertices[idx[(k + 2) % 3]].position - p;
            const float lu = glm::length(u), lv = glm::length(v);
            if (lu <= 0.0f || lv <= 0.0f) continue;
            const float angle = std::acos(glm::clamp(glm::dot(u, v) / (lu * lv), -1.0f, 1.0f));
            tan[idx[k]] += ft * angle;
            bit[idx[k]] += fb * angle;
        }
    }
    for (size_t i = 0; i < n; ++i) {
        Vertex& v = mesh.vertices[i];
        glm::vec3 t = tan[i] - v.normal * glm::dot(v.normal, tan[i]);
        float len = glm::length(t);
        if (len < 1e-12f) {
            // No usable UV derivative: pick any unit vector perpendicular to the normal.
            const glm::vec3 axis = std::abs(v.normal.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            t = glm::normalize(glm::cross(axis, v.normal));
            len = 1.0f;
        }
        t /= len;
        const float sign = glm::dot(glm::cross(v.normal, t), bit[i]) < 0.0f ? -1.0f : 1.0f;
        v.tangent = glm::vec4(t, sign);
    }
    mesh.has_tangents = true;
}

}  // namespace relief::mesh
