// SPDX-License-Identifier: MIT
#include "mesh/subdivision.h"

#include "mesh/displacement.h"
#include "mesh/tangents.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace relief::mesh {

// Linear as the tessellator and the geometry shader interpolate the patch (techniques/tess/tess.tese), so the
// dense meshes (VS displacement, the ground truth) displace the same surface as they do: the base mesh's facets,
// moved along its interpolated displacement normals. (A Phong-curved subdivision ballooned a 6-triangle pyramid
// away from the panes it judged, and opened cracks along hard edges, whose two sides curve differently.)
Vertex interpolate_vertex(const Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, float wa, float wb,
                          float wc) {
    const Vertex &va = m.vertices[a], &vb = m.vertices[b], &vc = m.vertices[c];
    Vertex v;
    v.position = wa * va.position + wb * vb.position + wc * vc.position;
    const glm::vec3 nrm = wa * va.normal + wb * vb.normal + wc * vc.normal;
    v.normal = glm::length(nrm) > 0.0f ? glm::normalize(nrm) : va.normal;
    v.uv = wa * va.uv + wb * vb.uv + wc * vc.uv;
    const glm::vec3 t = wa * glm::vec3(va.tangent) + wb * glm::vec3(vb.tangent) + wc * glm::vec3(vc.tangent);
    v.tangent = glm::vec4(glm::length(t) > 0.0f ? glm::normalize(t) : glm::vec3(va.tangent), va.tangent.w);
    return v;
}

DisplacementVertex interpolate_displacement(const Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, float wa,
                                            float wb, float wc) {
    const DisplacementVertex &da = m.displacement[a], &db = m.displacement[b], &dc = m.displacement[c];
    DisplacementVertex d;
    // Zero stays zero ("use the vertex normal"), as the shaders' displacement_direction reads it.
    d.normal = wa * da.normal + wb * db.normal + wc * dc.normal;
    if (glm::length(d.normal) > 0.0f) d.normal = glm::normalize(d.normal);
    d.seam_weight = wa * da.seam_weight + wb * db.seam_weight + wc * dc.seam_weight;
    d.seam_height = wa * da.seam_height + wb * db.seam_height + wc * dc.seam_height;
    return d;
}

namespace {

/// Appends interpolate_vertex / interpolate_displacement at weights (wa, wb, wc) of `in`'s a, b, c to `out`.
std::uint32_t add_point(const Mesh& in, Mesh& out, std::uint32_t a, std::uint32_t b, std::uint32_t c, float wa,
                        float wb, float wc) {
    out.vertices.push_back(interpolate_vertex(in, a, b, c, wa, wb, wc));
    if (!in.displacement.empty()) out.displacement.push_back(interpolate_displacement(in, a, b, c, wa, wb, wc));
    return std::uint32_t(out.vertices.size() - 1);
}

}  // namespace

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

/// Each triangle becomes n² on a barycentric grid (positions and attributes interpolated linearly). Points on an
/// original edge are keyed by the edge's vertex indices, so triangles sharing an edge share its new vertices (the
/// result is welded where the input is) and displacement opens no cracks.
Mesh subdivide_triangles(const Mesh& in, int n) {
    Mesh out;
    out.name = in.name;
    out.has_normals = in.has_normals, out.has_uvs = in.has_uvs, out.has_tangents = in.has_tangents;
    out.vertices = in.vertices;
    out.displacement = in.displacement;
    if (n <= 1) {
        out.indices = in.indices;
        return out;
    }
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
                    if (inserted) add_point(in, out, a, b, a, float(n - wb) / float(n), float(wb) / float(n), 0.0f);
                    id = it->second;
                } else {
                    id = add_point(in, out, idx[0], idx[1], idx[2], float(k) / float(n), float(i) / float(n),
                                   float(j) / float(n));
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

TriangleEdges triangle_edges(const Mesh& m) {
    const float tolerance = 1e-5f * glm::length(compute_bounds(m).extent());
    const std::vector<std::uint32_t> group = position_groups(m, tolerance);
    std::unordered_map<std::uint64_t, std::uint32_t> ids;
    TriangleEdges e;
    e.position_of = group;
    e.edge_of.resize(m.indices.size() / 3 * 3);
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
        for (size_t k = 0; k < 3; ++k) {
            std::uint64_t a = group[m.indices[t + k]], b = group[m.indices[t + (k + 1) % 3]];
            if (a > b) std::swap(a, b);
            e.edge_of[t + k] = ids.try_emplace((a << 32) | b, std::uint32_t(ids.size())).first->second;
        }
    e.edge_count = std::uint32_t(ids.size());
    return e;
}

std::vector<int> edge_levels(const TriangleEdges& edges, const std::vector<int>& levels) {
    std::vector<int> out(edges.edge_count, 1);
    for (size_t i = 0; i < edges.edge_of.size(); ++i)
        out[edges.edge_of[i]] = std::max(out[edges.edge_of[i]], levels[i / 3]);
    return out;
}

namespace {
/// Points strictly inside a level-n triangle: a level n - 3 grid for n >= 3, else the centroid alone.
int inner_grid_level(int n) { return std::max(n - 3, 0); }
bool stays_whole(int n, const int e[3]) { return n <= 1 && e[0] == 1 && e[1] == 1 && e[2] == 1; }
}  // namespace

AdaptiveCount count_adaptive(const Mesh& in, const TriangleEdges& edges, const std::vector<int>& levels) {
    const std::vector<int> el = edge_levels(edges, levels);
    AdaptiveCount c;
    c.vertices = in.vertices.size();
    for (int e : el) c.vertices += std::uint64_t(e - 1);
    for (size_t t = 0; t < levels.size(); ++t) {
        const int n = std::max(levels[t], 1);
        const int e[3] = {el[edges.edge_of[3 * t]], el[edges.edge_of[3 * t + 1]], el[edges.edge_of[3 * t + 2]]};
        if (stays_whole(n, e)) {
            c.triangles += 1;
            continue;
        }
        const std::uint64_t m = std::uint64_t(inner_grid_level(n));
        c.triangles += m * m + 3 * m + std::uint64_t(e[0] + e[1] + e[2]);
        c.vertices += (m + 1) * (m + 2) / 2;
    }
    return c;
}

Mesh subdivide_adaptive(const Mesh& in, const TriangleEdges& edges, const std::vector<int>& levels,
                        std::vector<std::uint32_t>* positions) {
    Mesh out;
    out.name = in.name;
    out.has_normals = in.has_normals, out.has_uvs = in.has_uvs, out.has_tangents = in.has_tangents;
    out.vertices = in.vertices;
    out.displacement = in.displacement;
    const std::vector<int> el = edge_levels(edges, levels);
    const AdaptiveCount count = count_adaptive(in, edges, levels);
    out.vertices.reserve(size_t(count.vertices));
    if (!in.displacement.empty()) out.displacement.reserve(size_t(count.vertices));
    out.indices.reserve(size_t(count.triangles) * 3);
    // Position ids, when asked for: the base's groups, then each position edge's inner points (edge_offset[E] +
    // their place from the edge's lower group), then every inner point its own.
    std::vector<std::uint32_t> edge_offset;
    std::uint32_t next_position = 0;
    if (positions) {
        positions->assign(edges.position_of.begin(), edges.position_of.end());
        for (std::uint32_t g : edges.position_of) next_position = std::max(next_position, g + 1);
        edge_offset.resize(el.size());
        for (size_t i = 0; i < el.size(); ++i) {
            edge_offset[i] = next_position;
            next_position += std::uint32_t(el[i] - 1);
        }
        positions->reserve(size_t(count.vertices));
    }
    // The points inside an edge, made once per vertex pair (the two sides of a seam have their own vertices,
    // at the same positions because both split the position edge alike): first index, from the lower vertex.
    std::unordered_map<std::uint64_t, std::uint32_t> edge_first;
    const auto edge_point = [&](std::uint32_t a, std::uint32_t b, std::uint32_t edge, int e, int p) {  // p of e from a
        if (p == 0) return a;
        if (p == e) return b;
        if (a > b) std::swap(a, b), p = e - p;
        const auto [it, inserted] =
            edge_first.try_emplace((std::uint64_t(a) << 32) | b, std::uint32_t(out.vertices.size()));
        if (inserted)
            for (int q = 1; q < e; ++q) {
                add_point(in, out, a, b, a, float(e - q) / float(e), float(q) / float(e), 0.0f);
                if (positions) {
                    const bool from_a = edges.position_of[a] <= edges.position_of[b];
                    positions->push_back(edge_offset[edge] + std::uint32_t((from_a ? q : e - q) - 1));
                }
            }
        return it->second + std::uint32_t(p - 1);
    };
    const auto inner_point = [&](std::uint32_t id) {
        if (positions) positions->push_back(next_position++);
        return id;
    };
    std::vector<std::uint32_t> inner, outer;
    for (size_t t = 0; t < levels.size(); ++t) {
        const std::uint32_t idx[3] = {in.indices[3 * t], in.indices[3 * t + 1], in.indices[3 * t + 2]};
        const int n = std::max(levels[t], 1);
        const int e[3] = {el[edges.edge_of[3 * t]], el[edges.edge_of[3 * t + 1]], el[edges.edge_of[3 * t + 2]]};
        if (stays_whole(n, e)) {
            out.indices.insert(out.indices.end(), idx, idx + 3);
            continue;
        }
        // Inner grid of level m: point (i, j) has weights (m - i - j + 1, i + 1, j + 1) / n on (v0, v1, v2).
        const int m = inner_grid_level(n);
        const auto slot = [m](int i, int j) { return size_t(j * (m + 1) - j * (j - 1) / 2 + i); };
        inner.assign(size_t((m + 1) * (m + 2) / 2), 0);
        for (int j = 0; j <= m; ++j)
            for (int i = 0; i + j <= m; ++i) {
                inner[slot(i, j)] = inner_point(
                    n < 3 ? add_point(in, out, idx[0], idx[1], idx[2], 1.0f / 3.0f, 1.0f / 3.0f, 1.0f / 3.0f)
                          : add_point(in, out, idx[0], idx[1], idx[2], float(m - i - j + 1) / float(n),
                                      float(i + 1) / float(n), float(j + 1) / float(n)));
            }
        for (int j = 0; j < m; ++j)
            for (int i = 0; i + j < m; ++i) {
                out.indices.insert(out.indices.end(),
                                   {inner[slot(i, j)], inner[slot(i + 1, j)], inner[slot(i, j + 1)]});
                if (i + j + 1 < m)
                    out.indices.insert(out.indices.end(),
                                       {inner[slot(i + 1, j)], inner[slot(i + 1, j + 1)], inner[slot(i, j + 1)]});
            }
        // The band between each edge (corner s to s + 1) and the inner grid's side facing it, zipped: always
        // advance along whichever row's next point comes first along the edge.
        for (int s = 0; s < 3; ++s) {
            const int parts = e[s];
            outer.clear();
            const std::uint32_t edge = edges.edge_of[3 * t + size_t(s)];
            for (int p = 0; p <= parts; ++p) outer.push_back(edge_point(idx[s], idx[(s + 1) % 3], edge, parts, p));
            const auto inner_at = [&](int b) {
                return s == 0 ? inner[slot(b, 0)] : s == 1 ? inner[slot(m - b, b)] : inner[slot(0, m - b)];
            };
            const auto inner_t = [&](int b) { return n < 3 ? 0.5 : double(1 + b) / double(n - 1); };
            int i = 0, j = 0;
            while (i < parts || j < m) {
                const bool along_edge = j == m || (i < parts && double(i + 1) / double(parts) <= inner_t(j + 1));
                if (along_edge) {
                    out.indices.insert(out.indices.end(), {outer[size_t(i)], outer[size_t(i + 1)], inner_at(j)});
                    ++i;
                } else {
                    out.indices.insert(out.indices.end(), {outer[size_t(i)], inner_at(j + 1), inner_at(j)});
                    ++j;
                }
            }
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
