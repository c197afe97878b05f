// SPDX-License-Identifier: MIT
#include "mesh/edge_refine.h"

#include "mesh/displacement.h"
#include "mesh/subdivision.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace relief::mesh {

namespace {
std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(a) << 32) | b;
}
}  // namespace

EdgeRefineReport refine_edges(Mesh& m, const VertexField& field, const EdgeRefineOptions& options,
                              std::vector<std::uint32_t> positions) {
    EdgeRefineReport report;
    if (options.max_rounds <= 0 || m.indices.size() < 3) return report;
    const bool has_displacement = !m.displacement.empty();
    const DisplacementVertex none{};
    const auto displacement_of = [&](std::uint32_t i) -> const DisplacementVertex& {
        return has_displacement ? m.displacement[i] : none;
    };
    // Positions as triangle_edges groups them; a midpoint's group is its position edge's, so the midpoints of
    // the two sides of a seam edge are one position too.
    std::uint32_t groups = 0;
    std::vector<std::uint32_t> group = std::move(positions);
    if (group.size() == m.vertices.size()) {
        for (std::uint32_t g : group) groups = std::max(groups, g + 1);
    } else {
        const float tolerance = 1e-5f * std::max(glm::length(compute_bounds(m).extent()), 1e-20f);
        group = position_groups(m, tolerance, &groups);
    }
    std::vector<float> value(m.vertices.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, value.size(), 16384), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i)
            value[i] = field(m.vertices[i], displacement_of(std::uint32_t(i)));
    });
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
        return std::pair{interpolate_vertex(m, a, b, a, 0.5f, 0.5f, 0.0f),
                         has_displacement ? interpolate_displacement(m, a, b, a, 0.5f, 0.5f, 0.0f) : none};
    };
    const auto deviates = [&](std::uint32_t a, std::uint32_t b) {
        const auto [v, d] = midpoint(a, b);
        return std::abs(field(v, d) - 0.5f * (value[a] + value[b])) > options.tolerance;
    };

    std::vector<char> active(m.indices.size() / 3, 1);
    std::vector<std::uint8_t> mask;
    std::vector<char> deviating;  // per triangle corner: its side of the edge to the next corner deviates
    std::vector<char> touched;    // per position
    std::vector<std::uint32_t> indices;
    std::vector<char> next_active;
    for (int round = 0; round < options.max_rounds; ++round) {
        const size_t triangles = m.indices.size() / 3;
        // 1. Decide each position edge of the triangles last made: split when any side of it deviates. Each
        // corner evaluates its own side (in parallel: the only costly part), then the few edges that deviate are
        // gathered by position, so a side that does not deviate splits with the one that does.
        deviating.assign(triangles * 3, 0);
        tbb::parallel_for(tbb::blocked_range<size_t>(0, triangles, 4096), [&](const tbb::blocked_range<size_t>& r) {
            for (size_t t = r.begin(); t != r.end(); ++t) {
                if (!active[t]) continue;
                for (size_t k = 0; k < 3; ++k) {
                    const std::uint32_t a = m.indices[3 * t + k], b = m.indices[3 * t + (k + 1) % 3];
                    deviating[3 * t + k] = group[a] != group[b] && deviates(a, b) ? 1 : 0;
                }
            }
        });
        std::unordered_set<std::uint64_t> split;
        touched.assign(groups, 0);  // positions at an end of a split edge: the only corners worth looking up
        for (size_t c = 0; c < deviating.size(); ++c)
            if (deviating[c]) {
                const size_t t = c / 3, k = c % 3;
                const std::uint32_t ga = group[m.indices[3 * t + k]], gb = group[m.indices[3 * t + (k + 1) % 3]];
                split.insert(pair_key(ga, gb));
                touched[ga] = touched[gb] = 1;
            }
        if (split.empty()) break;
        // 2. What the round would make: a triangle with k split edges becomes k + 1; one midpoint per vertex pair.
        mask.assign(triangles, 0);
        std::uint64_t new_triangles = 0;
        std::unordered_map<std::uint64_t, std::uint32_t> mid_of;
        std::vector<std::pair<std::uint32_t, std::uint32_t>> new_pairs;
        for (size_t t = 0; t < triangles; ++t) {
            if (!active[t]) continue;
            for (size_t k = 0; k < 3; ++k) {
                const std::uint32_t a = m.indices[3 * t + k], b = m.indices[3 * t + (k + 1) % 3];
                const std::uint32_t ga = group[a], gb = group[b];
                if (ga == gb || !touched[ga] || !touched[gb] || !split.count(pair_key(ga, gb))) continue;
                mask[t] |= std::uint8_t(1u << k);
                ++new_triangles;
                const auto [it, inserted] =
                    mid_of.try_emplace(pair_key(a, b), std::uint32_t(m.vertices.size() + new_pairs.size()));
                if (inserted) new_pairs.emplace_back(std::min(a, b), std::max(a, b));
            }
        }
        if (new_triangles == 0) break;
        const std::uint64_t after_triangles = triangles + new_triangles,
                            after_vertices = m.vertices.size() + new_pairs.size();
        if (options.fits && !options.fits(after_triangles, after_vertices)) {
            report.stopped_by_budget = true;
            report.refused_triangles = after_triangles;
            report.refused_vertices = after_vertices;
            break;
        }
        report.edges_split += split.size();
        ++report.rounds;

        // 3. The midpoints, in the order the pairs were met.
        m.vertices.reserve(size_t(after_vertices));
        if (has_displacement) m.displacement.reserve(size_t(after_vertices));
        std::unordered_map<std::uint64_t, std::uint32_t> mid_group;
        for (const auto& [a, b] : new_pairs) {
            const auto [v, d] = midpoint(a, b);
            m.vertices.push_back(v);
            if (has_displacement) m.displacement.push_back(d);
            value.push_back(field(v, d));
            const auto [it, inserted] = mid_group.try_emplace(pair_key(group[a], group[b]), groups);
            if (inserted) ++groups;
            group.push_back(it->second);
        }

        // 4. The triangles: split ones are replaced by their children (the next round's only candidates).
        indices.clear();
        indices.reserve(size_t(after_triangles) * 3);
        next_active.clear();
        next_active.reserve(size_t(after_triangles));
        const auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, char made) {
            indices.insert(indices.end(), {a, b, c});
            next_active.push_back(made);
        };
        for (size_t t = 0; t < triangles; ++t) {
            const std::uint32_t v[3] = {m.indices[3 * t], m.indices[3 * t + 1], m.indices[3 * t + 2]};
            const unsigned bits = mask[t];
            if (bits == 0) {
                emit(v[0], v[1], v[2], 0);
                continue;
            }
            const auto mid = [&](int k) { return mid_of.at(pair_key(v[k], v[(k + 1) % 3])); };
            switch (std::popcount(bits)) {
                case 1: {  // split edge s (corner s to s + 1): two triangles sharing the opposite corner
                    const int s = std::countr_zero(bits);
                    const std::uint32_t ms = mid(s), o = v[(s + 2) % 3];
                    emit(v[s], ms, o, 1);
                    emit(ms, v[(s + 1) % 3], o, 1);
                    break;
                }
                case 2: {  // whole edge u from p to q; split edges q-r (m1) and r-p (m2): the corner at r, and a quad
                    const int u = std::countr_zero(~bits & 7u);
                    const std::uint32_t p = v[u], q = v[(u + 1) % 3], r = v[(u + 2) % 3];
                    const std::uint32_t m1 = mid((u + 1) % 3), m2 = mid((u + 2) % 3);
                    emit(m1, r, m2, 1);
                    const auto length2 = [&](std::uint32_t a, std::uint32_t b) {
                        const glm::vec3 d = m.vertices[a].position - m.vertices[b].position;
                        return glm::dot(d, d);
                    };
                    if (length2(p, m1) <= length2(q, m2)) {
                        emit(p, q, m1, 1);
                        emit(p, m1, m2, 1);
                    } else {
                        emit(p, q, m2, 1);
                        emit(q, m1, m2, 1);
                    }
                    break;
                }
                default: {  // all three: four triangles
                    const std::uint32_t m0 = mid(0), m1 = mid(1), m2 = mid(2);
                    emit(v[0], m0, m2, 1);
                    emit(m0, v[1], m1, 1);
                    emit(m2, m1, v[2], 1);
                    emit(m0, m1, m2, 1);
                    break;
                }
            }
        }
        m.indices.swap(indices);
        active.swap(next_active);
    }
    return report;
}

}  // namespace relief::mesh
