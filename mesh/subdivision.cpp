// SPDX-License-Identifier: MIT
#include "mesh/subdivision.h"

#include "mesh/tangents.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

namespace relief::mesh {

/// Mirrors u on every triangle right of x = 0 (duplicating its vertices), so the right half has tangent.w = -1.
Mesh mirror_right_half(const Mesh& plane) {
    Mesh out;
    out.name = "mirrored-plane";
    out.has_normals = out.has_uvs = true;
    for (size_t t = 0; t + 2 < plane.indices.size(); t += 3) {
        const Vertex* v[3] = {&plane.vertices[plane.indices[t]], &plane.vertices[plane.indices[t + 1]],
                              &plane.vertices[plane.indices[t + 2]]};
        const bool right = (v[0]->position.x + v[1]->position.x + v[2]->position.x) > 0.0f;
        for (const Vertex* src : v) {
            Vertex copy = *src;
            if (right) copy.uv.x = 2.0f * 1.0f - copy.uv.x;  // the plane's u spans [0,2]; mirror about u = 1 (x = 0)
            out.indices.push_back(std::uint32_t(out.vertices.size()));
            out.vertices.push_back(copy);
        }
    }
    compute_tangents(out);
    return out;
}

/// Each triangle becomes n² on a barycentric grid (positions Phong-tessellated, attributes interpolated). Points on an
/// original edge are keyed by the edge's vertex indices, so triangles sharing an edge share its new vertices (the
/// result is welded where the input is) and displacement opens no cracks.
Mesh subdivide_triangles(const Mesh& in, int n) {
    Mesh out;
    out.name = in.name;
    out.has_normals = in.has_normals, out.has_uvs = in.has_uvs, out.has_tangents = in.has_tangents;
    out.vertices = in.vertices;
    if (n <= 1) {
        out.indices = in.indices;
        return out;
    }
    const auto mix = [](const Vertex& a, const Vertex& b, const Vertex& c, float wa, float wb, float wc) {
        Vertex v;
        // Phong tessellation (Boubekeur & Alexa 2008, shape factor 3/4): the linear point pulled towards the
        // corners' tangent planes, so the dense mesh is curved like the shading normals, not faceted.
        const glm::vec3 p = wa * a.position + wb * b.position + wc * c.position;
        const auto onto_plane = [&p](const Vertex& q) {
            const glm::vec3 n = glm::normalize(q.normal);
            return p - glm::dot(p - q.position, n) * n;
        };
        const glm::vec3 projected = wa * onto_plane(a) + wb * onto_plane(b) + wc * onto_plane(c);
        v.position = 0.25f * p + 0.75f * projected;
        const glm::vec3 nrm = wa * a.normal + wb * b.normal + wc * c.normal;
        v.normal = glm::length(nrm) > 0.0f ? glm::normalize(nrm) : a.normal;
        v.uv = wa * a.uv + wb * b.uv + wc * c.uv;
        const glm::vec3 t = wa * glm::vec3(a.tangent) + wb * glm::vec3(b.tangent) + wc * glm::vec3(c.tangent);
        v.tangent = glm::vec4(glm::length(t) > 0.0f ? glm::normalize(t) : glm::vec3(a.tangent), a.tangent.w);
        return v;
    };
    std::map<std::tuple<std::uint32_t, std::uint32_t, int>, std::uint32_t> edge_points;
    std::vector<std::uint32_t> grid;
    for (size_t t = 0; t + 2 < in.indices.size(); t += 3) {
        const std::uint32_t idx[3] = {in.indices[t], in.indices[t + 1], in.indices[t + 2]};
        grid.assign(size_t((n + 1) * (n + 2) / 2), 0);
        const auto slot = [n](int i, int j) { return size_t(j * (n + 1) - j * (j - 1) / 2 + i); };  // i + j <= n
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i + j <= n; ++i) {
                const int k = n - i - j;  // weights: idx0 k/n, idx1 i/n, idx2 j/n
                const int w[3] = {k, i, j};
                int zero = -1, corner = -1;
                for (int c = 0; c < 3; ++c) {
                    if (w[c] == 0) zero = c;
                    if (w[c] == n) corner = c;
                }
                std::uint32_t id = 0;
                if (corner >= 0) {
                    id = idx[corner];
                } else if (zero >= 0) {  // on the edge opposite `zero`: shared with the neighbour
                    std::uint32_t a = idx[(zero + 1) % 3], b = idx[(zero + 2) % 3];
                    int wb = w[(zero + 2) % 3];
                    if (a > b) std::swap(a, b), wb = n - wb;
                    const auto [it, inserted] = edge_points.try_emplace({a, b, wb}, std::uint32_t(out.vertices.size()));
                    if (inserted)
                        out.vertices.push_back(mix(in.vertices[a], in.vertices[b], in.vertices[a],
                                                   float(n - wb) / float(n), float(wb) / float(n), 0.0f));
                    id = it->second;
                } else {
                    id = std::uint32_t(out.vertices.size());
                    out.vertices.push_back(mix(in.vertices[idx[0]], in.vertices[idx[1]], in.vertices[idx[2]],
                                               float(k) / float(n), float(i) / float(n), float(j) / float(n)));
                }
                grid[slot(i, j)] = id;
            }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i + j < n; ++i) {
                out.indices.insert(out.indices.end(), {grid[slot(i, j)], grid[slot(i + 1, j)], grid[slot(i, j + 1)]});
                if (i + j + 1 < n)
                    out.indices.insert(out.indices.end(),
                                       {grid[slot(i + 1, j)], grid[slot(i + 1, j + 1)], grid[slot(i, j + 1)]});
            }
    }
    return out;
}

/// World units per UV unit: sqrt(3D area / UV area) over the mesh.
float uv_world_scale(const Mesh& m) {
    double area3 = 0.0, area_uv = 0.0;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const Vertex& a = m.vertices[m.indices[t]];
        const Vertex& b = m.vertices[m.indices[t + 1]];
        const Vertex& c = m.vertices[m.indices[t + 2]];
        area3 += 0.5 * double(glm::length(glm::cross(b.position - a.position, c.position - a.position)));
        const glm::vec2 e1 = b.uv - a.uv, e2 = c.uv - a.uv;
        area_uv += 0.5 * std::abs(double(e1.x * e2.y - e1.y * e2.x));
    }
    return area_uv > 0.0 && area3 > 0.0 ? float(std::sqrt(area3 / area_uv)) : 1.0f;
}

}  // namespace relief::mesh
