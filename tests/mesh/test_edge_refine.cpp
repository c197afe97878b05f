// SPDX-License-Identifier: MIT
// mesh::refine_edges: splits where a vertex quantity bends, along the bend only, without T-junctions.
#include "mesh/displacement.h"
#include "mesh/edge_refine.h"
#include "mesh/primitives.h"
#include "mesh/subdivision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <utility>

using namespace relief;

namespace {

/// Every edge of `m` by position used exactly once in each direction (a closed mesh with no T-junction or hole:
/// a T-junction leaves the long edge with one side only); no degenerate triangle.
void expect_watertight(const mesh::Mesh& m) {
    const float tolerance = 1e-5f * glm::length(mesh::compute_bounds(m).extent());
    const std::vector<std::uint32_t> group = mesh::position_groups(m, tolerance);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (size_t t = 0; t < m.indices.size(); t += 3)
        for (size_t k = 0; k < 3; ++k) {
            const std::uint32_t a = group[m.indices[t + k]], b = group[m.indices[t + (k + 1) % 3]];
            ASSERT_NE(a, b) << "degenerate triangle " << t / 3;
            ++directed[{a, b}];
        }
    for (const auto& [edge, uses] : directed) {
        EXPECT_EQ(uses, 1) << "edge used twice in one direction";
        EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "an edge with one side only: a T-junction";
    }
}

/// A smoothed step in u at u = 0.43 (off the grid's lines), 0 to 1 over 0.01 uv.
float step_at_043(const mesh::Vertex& v, const mesh::DisplacementVertex&) {
    return float(std::clamp((v.uv.x - 0.43) / 0.01 + 0.5, 0.0, 1.0));
}

}  // namespace

// Only edges that cross the step bend: every vertex the refinement adds lies within one grid edge of the step,
// and at least one is added per round there.
TEST(EdgeRefine, StepRefinesAlongTheStepOnly) {
    mesh::Mesh plane = mesh::subdivide_triangles(mesh::make_plane(2.0f, 1), 32);  // uv [0,1]², edges 1/32 long
    const size_t before = plane.vertices.size(), triangles_before = plane.triangle_count();
    std::set<std::pair<float, float>> old_uvs;
    for (const mesh::Vertex& v : plane.vertices) old_uvs.insert({v.uv.x, v.uv.y});
    mesh::EdgeRefineOptions options;
    options.max_rounds = 3;
    options.tolerance = 0.02f;
    const mesh::EdgeRefineReport report = mesh::refine_edges(plane, step_at_043, options);
    EXPECT_EQ(report.rounds, 3);
    EXPECT_FALSE(report.stopped_by_budget);
    ASSERT_GT(plane.vertices.size(), before);
    EXPECT_GT(plane.triangle_count(), triangles_before);
    std::vector<glm::vec2> added;  // vertices renumbered: the new ones are those at new uvs
    for (const mesh::Vertex& v : plane.vertices)
        if (!old_uvs.count({v.uv.x, v.uv.y})) added.push_back(v.uv);
    EXPECT_EQ(added.size(), plane.vertices.size() - before);
    for (const glm::vec2 uv : added)
        EXPECT_LT(std::abs(uv.x - 0.43f), 1.5f / 32.0f) << "a vertex far from the step at u = " << uv.x;
    // Along the whole step: a new vertex near it in every row of the grid.
    for (int row = 0; row < 32; ++row) {
        bool found = false;
        for (const glm::vec2 uv : added)
            found = found || (uv.y >= float(row) / 32.0f && uv.y <= float(row + 1) / 32.0f);
        EXPECT_TRUE(found) << "row " << row;
    }
    // Every point lies on the plane it refines (linear interpolation: z stays 0 on the built-in plane's grid).
    const mesh::Bounds b = mesh::compute_bounds(plane);
    EXPECT_NEAR(b.extent().y, 0.0f, 1e-6f) << "the plane lies in y = 0";
}

// A height that does not bend (flat, or linear in uv) refines nothing.
TEST(EdgeRefine, FlatOrLinearHeightRefinesNothing) {
    for (const mesh::VertexField& field :
         {mesh::VertexField([](const mesh::Vertex&, const mesh::DisplacementVertex&) { return 0.5f; }),
          mesh::VertexField([](const mesh::Vertex&v, const mesh::DisplacementVertex&) { return 0.25f * v.uv.x; })}) {
        mesh::Mesh plane = mesh::subdivide_triangles(mesh::make_plane(2.0f, 1), 8);
        const mesh::Mesh copy = plane;
        mesh::EdgeRefineOptions options;
        options.max_rounds = 4;
        options.tolerance = 0.001f;
        const mesh::EdgeRefineReport report = mesh::refine_edges(plane, field, options);
        EXPECT_EQ(report.rounds, 0);
        EXPECT_EQ(report.edges_split, 0u);
        EXPECT_EQ(plane.indices, copy.indices);
        EXPECT_EQ(plane.vertices.size(), copy.vertices.size());
    }
}

// A box split at every edge (each face its own uv square, so both sides of every edge see different heights)
// refined on a height that differs across the seams stays closed: the edges are decided by position, so both
// sides of a seam split alike, whichever side's heights asked for it. The displacement data is interpolated too.
TEST(EdgeRefine, SeamSplitBoxStaysWatertight) {
    mesh::Mesh box = mesh::subdivide_triangles(mesh::make_cube(1.4f, 1, glm::vec2(1.0f)), 3);
    box.displacement = mesh::displacement_frames(box, [](glm::vec2 uv) { return uv.x; });
    mesh::EdgeRefineOptions options;
    options.max_rounds = 4;
    options.tolerance = 0.01f;
    const mesh::EdgeRefineReport report = mesh::refine_edges(
        box,
        [](const mesh::Vertex& v, const mesh::DisplacementVertex&) {
            return 0.5f + 0.5f * std::sin(9.0f * v.uv.x) * std::cos(7.0f * v.uv.y);
        },
        options);
    EXPECT_EQ(report.rounds, 4);
    EXPECT_GT(box.triangle_count(), 2u * 12u * 9u) << "refined a good part of it";
    ASSERT_EQ(box.displacement.size(), box.vertices.size());
    for (size_t i = 0; i < box.vertices.size(); ++i)
        ASSERT_NEAR(glm::length(box.displacement[i].normal), 1.0f, 1e-4f) << "vertex " << i;
    expect_watertight(box);
}

// A round that would not fit is not made, and the report says so with the size it would have had.
TEST(EdgeRefine, BudgetStopsBeforeTheRoundThatWouldExceedIt) {
    mesh::Mesh plane = mesh::subdivide_triangles(mesh::make_plane(2.0f, 1), 32);
    mesh::EdgeRefineOptions options;
    options.max_rounds = 4;
    options.tolerance = 0.02f;
    mesh::Mesh once = plane;
    options.max_rounds = 1;
    mesh::refine_edges(once, step_at_043, options);
    const std::uint64_t limit = once.triangle_count();  // one round fits, the second does not
    options.max_rounds = 4;
    options.fits = [&](std::uint64_t triangles, std::uint64_t) { return triangles <= limit; };
    const mesh::EdgeRefineReport report = mesh::refine_edges(plane, step_at_043, options);
    EXPECT_EQ(report.rounds, 1);
    EXPECT_TRUE(report.stopped_by_budget);
    EXPECT_GT(report.refused_triangles, limit);
    EXPECT_EQ(plane.triangle_count(), limit);
}

// subdivide_adaptive's position ids group the result's vertices exactly as position_groups does (the copies of a
// seam vertex, and of the points on a seam edge, share one), so the refinement given them makes the same mesh.
TEST(EdgeRefine, AdaptiveSubdivisionsPositionIdsAreThePositionGroups) {
    const mesh::Mesh box = mesh::make_cube(1.4f, 1, glm::vec2(1.0f));
    const mesh::TriangleEdges edges = mesh::triangle_edges(box);
    const std::vector<int> levels = {1, 2, 3, 4, 5, 7, 1, 9, 2, 6, 3, 1};
    std::vector<std::uint32_t> ids;
    const mesh::Mesh out = mesh::subdivide_adaptive(box, edges, levels, &ids);
    ASSERT_EQ(ids.size(), out.vertices.size());
    const std::vector<std::uint32_t> group =
        mesh::position_groups(out, 1e-5f * glm::length(mesh::compute_bounds(out).extent()));
    std::map<std::uint32_t, std::uint32_t> group_of_id, id_of_group;
    for (size_t i = 0; i < ids.size(); ++i) {
        EXPECT_EQ(group_of_id.try_emplace(ids[i], group[i]).first->second, group[i]) << "one id, two positions";
        EXPECT_EQ(id_of_group.try_emplace(group[i], ids[i]).first->second, ids[i]) << "one position, two ids";
    }
    const mesh::VertexField field = [](const mesh::Vertex& v, const mesh::DisplacementVertex&) {
        return 0.5f + 0.5f * std::sin(9.0f * v.uv.x) * std::cos(7.0f * v.uv.y);
    };
    mesh::EdgeRefineOptions options;
    options.max_rounds = 2;
    options.tolerance = 0.01f;
    mesh::Mesh found = out, given = out;
    mesh::refine_edges(found, field, options);
    mesh::refine_edges(given, field, options, ids);
    EXPECT_GT(given.triangle_count(), out.triangle_count());
    EXPECT_EQ(given.indices, found.indices);
    expect_watertight(given);
}
