// SPDX-License-Identifier: MIT
#include "mesh/displacement.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace relief::mesh {

namespace {

struct CellHash {
    size_t operator()(const glm::ivec3& c) const {
        return (size_t(std::uint32_t(c.x)) * 73856093u) ^ (size_t(std::uint32_t(c.y)) * 19349663u) ^
               (size_t(std::uint32_t(c.z)) * 83492791u);
    }
};

float corner_angle(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
    const glm::vec3 u = a - p, v = b - p;
    const float lu = glm::length(u), lv = glm::length(v);
    if (lu <= 0.0f || lv <= 0.0f) return 0.0f;
    return std::acos(std::clamp(glm::dot(u, v) / (lu * lv), -1.0f, 1.0f));
}

/// True when two uvs differ by other than whole tiles.
bool different_uv(glm::vec2 a, glm::vec2 b) {
    const glm::vec2 d = a - b;
    return std::abs(d.x - std::round(d.x)) > 1e-5f || std::abs(d.y - std::round(d.y)) > 1e-5f;
}

/// Per triangle corner 3t + k: whether the edge from corner k to k + 1 is mapped differently by another
/// triangle sharing it (by position), other than by one common whole-tile shift.
std::vector<char> seam_edge_flags(const Mesh& mesh, const std::vector<std::uint32_t>& group) {
    struct Edge {
        glm::vec2 uv_low, uv_high;  // as the first triangle maps the edge's lower and higher group
        bool seam = false;
    };
    std::unordered_map<std::uint64_t, Edge> edges;
    edges.reserve(mesh.indices.size() / 2);  // about 1.5 edges a triangle
    std::vector<std::uint64_t> key_of(mesh.indices.size() / 3 * 3, std::uint64_t(-1));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        for (size_t k = 0; k < 3; ++k) {
            std::uint32_t a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
            if (group[a] > group[b]) std::swap(a, b);
            if (group[a] == group[b]) continue;
            const std::uint64_t key = (std::uint64_t(group[a]) << 32) | group[b];
            key_of[t + k] = key;
            const auto [it, inserted] = edges.try_emplace(key, Edge{mesh.vertices[a].uv, mesh.vertices[b].uv});
            if (inserted) continue;
            const glm::vec2 da = mesh.vertices[a].uv - it->second.uv_low, db = mesh.vertices[b].uv - it->second.uv_high;
            if (different_uv(da, glm::vec2(0.0f)) || different_uv(db, glm::vec2(0.0f)) || glm::length(da - db) > 1e-5f)
                it->second.seam = true;
        }
    std::vector<char> flags(key_of.size(), 0);
    for (size_t c = 0; c < key_of.size(); ++c)
        if (key_of[c] != std::uint64_t(-1)) flags[c] = edges.at(key_of[c]).seam ? 1 : 0;
    return flags;
}

std::vector<std::uint32_t> groups_of(const Mesh& mesh) {
    const Bounds b = compute_bounds(mesh);
    return position_groups(mesh, 1e-5f * std::max(glm::length(b.extent()), 1e-20f));
}

}  // namespace

std::vector<std::uint32_t> seam_edge_masks(const Mesh& mesh) {
    std::vector<std::uint32_t> masks(mesh.indices.size() / 3, 0);
    if (mesh.vertices.empty()) return masks;
    const std::vector<char> on_seam = seam_edge_flags(mesh, groups_of(mesh));
    for (size_t c = 0; c < on_seam.size(); ++c)
        if (on_seam[c]) masks[c / 3] |= 1u << (c % 3);
    return masks;
}

std::vector<std::uint32_t> position_groups(const Mesh& mesh, float tolerance, std::uint32_t* count) {
    // Cells 16 tolerances wide, each a list of representatives (head per cell, `next` links). A vertex joins
    // the lowest-numbered representative within tolerance; only the cells that tolerance reaches are searched
    // (its own, and a neighbour where it lies within tolerance of that side), so float noise across a cell
    // border does not split a position and most vertices cost one look-up (the ground truth groups millions).
    const float tol = std::max(tolerance, 1e-30f);
    const float cell = 16.0f * tol;
    std::unordered_map<glm::ivec3, std::uint32_t, CellHash> head;
    head.reserve(mesh.vertices.size());
    std::vector<std::uint32_t> group(mesh.vertices.size());
    std::vector<glm::vec3> rep_pos;
    std::vector<std::uint32_t> next;  // per representative: the next one in its cell
    constexpr std::uint32_t kNone = std::uint32_t(-1);
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec3 p = mesh.vertices[i].position;
        const glm::vec3 q = p / cell;
        const glm::ivec3 c(glm::floor(q));
        glm::ivec3 lo(0), hi(0);
        for (int a = 0; a < 3; ++a) {
            const float f = (q[a] - float(c[a])) * cell;  // distance from the cell's lower side
            lo[a] = f < tol ? -1 : 0;
            hi[a] = cell - f < tol ? 1 : 0;
        }
        std::uint32_t found = kNone;
        for (int dz = lo.z; dz <= hi.z; ++dz)
            for (int dy = lo.y; dy <= hi.y; ++dy)
                for (int dx = lo.x; dx <= hi.x; ++dx) {
                    const auto it = head.find(c + glm::ivec3(dx, dy, dz));
                    if (it == head.end()) continue;
                    for (std::uint32_t r = it->second; r != kNone; r = next[r])
                        if (r < found && glm::length(rep_pos[r] - p) <= tolerance) found = r;
                }
        if (found == kNone) {
            found = std::uint32_t(rep_pos.size());
            rep_pos.push_back(p);
            const auto [it, inserted] = head.try_emplace(c, found);
            next.push_back(inserted ? kNone : it->second);
            if (!inserted) it->second = found;
        }
        group[i] = found;
    }
    if (count) *count = std::uint32_t(rep_pos.size());
    return group;
}

std::vector<DisplacementVertex> displacement_frames(const Mesh& mesh, const std::function<float(glm::vec2)>& height) {
    std::vector<DisplacementVertex> out(mesh.vertices.size());
    if (mesh.vertices.empty()) return out;
    const Bounds b = compute_bounds(mesh);
    std::uint32_t groups = 0;
    const std::vector<std::uint32_t> group = position_groups(mesh, 1e-5f * std::max(glm::length(b.extent()), 1e-20f), &groups);

    // Normals: sum over corners of angle * the corner's vertex normal, per position.
    std::vector<glm::vec3> sum(groups, glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = mesh.indices[t + size_t(k)];
            const glm::vec3 p = mesh.vertices[i].position;
            const float angle = corner_angle(p, mesh.vertices[mesh.indices[t + size_t((k + 1) % 3)]].position,
                                             mesh.vertices[mesh.indices[t + size_t((k + 2) % 3)]].position);
            const glm::vec3 n = mesh.vertices[i].normal;
            const float len = glm::length(n);
            if (len > 0.0f) sum[group[i]] += angle * (n / len);
        }
    }
    // Seams: a position whose vertices disagree on the uv (other than by whole tiles).
    std::vector<std::uint32_t> first(groups, std::uint32_t(-1));
    std::vector<char> seam(groups, 0);
    std::vector<double> height_sum(groups, 0.0);
    std::vector<std::uint32_t> members(groups, 0);
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const std::uint32_t g = group[i];
        if (first[g] == std::uint32_t(-1)) first[g] = std::uint32_t(i);
        else if (different_uv(mesh.vertices[first[g]].uv, mesh.vertices[i].uv)) seam[g] = 1;
    }
    // Seam edges: an edge whose two triangles map it differently (other than by one common whole-tile shift,
    // like a sphere's u = 0 / u = 4 seam) has different heights along it, so both end points are seam
    // positions, even one whose uvs differ only by whole tiles (a cube's corner).
    const std::vector<char> on_seam = seam_edge_flags(mesh, group);
    for (size_t c = 0; c < on_seam.size(); ++c)
        if (on_seam[c]) {
            const size_t t = c / 3 * 3, k = c % 3;
            seam[group[mesh.indices[t + k]]] = seam[group[mesh.indices[t + (k + 1) % 3]]] = 1;
        }
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        if (seam[group[i]]) {
            height_sum[group[i]] += double(height(mesh.vertices[i].uv));
            ++members[group[i]];
        }
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const std::uint32_t g = group[i];
        DisplacementVertex& d = out[i];
        const float len = glm::length(sum[g]);
        d.normal = len > 0.0f ? sum[g] / len : glm::normalize(mesh.vertices[i].normal);
        if (seam[g]) {
            d.seam_weight = 1.0f;
            d.seam_height = float(height_sum[g] / double(members[g]));
        } else {
            // Off seams the vertex's own height: a point between a seam vertex and this one blends towards
            // the line between the two agreed heights.
            d.seam_height = height(mesh.vertices[i].uv);
        }
    }
    return out;
}

}  // namespace relief::mesh
