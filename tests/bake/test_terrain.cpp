// SPDX-License-Identifier: MIT
// Height map -> terrain mesh, dense and simplified to an error bound.
#include "bake/ray_scene.h"
#include "bake/terrain.h"
#include "core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace relief;
using namespace relief::bake;

namespace {

maps::ImageF hill(int w, int h) {
    maps::ImageF img(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float u = float(x) / float(w - 1) - 0.5f, v = float(y) / float(h - 1) - 0.5f;
            img.at(x, y) = std::exp(-8.0f * (u * u + v * v)) + 0.05f * std::sin(20.0f * u);
        }
    return img;
}

/// Largest vertical distance between the samples and the mesh, measured by casting a vertical ray
/// through each sample (independent of how the mesh was built).
float measured_error(const mesh::Mesh& m, const maps::ImageF& img, const TerrainSettings& s) {
    const RayScene scene(m);
    const float depth = s.width * float(img.height - 1) / float(img.width - 1);
    float worst = 0.0f;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            // Nudge inwards by 1e-4 pixel so that rays on the border edges surely hit.
            const float fx = std::clamp(float(x), 1e-4f, float(img.width - 1) - 1e-4f);
            const float fy = std::clamp(float(y), 1e-4f, float(img.height - 1) - 1e-4f);
            const glm::vec3 o((fx / float(img.width - 1) - 0.5f) * s.width, 2.0f, (fy / float(img.height - 1) - 0.5f) * depth);
            const float top = 2.0f;
            const RayHit hit = scene.intersect(o, {0, -1, 0}, 0.0f, 100.0f);
            if (!hit.hit) return 1e9f;
            worst = std::max(worst, std::abs((top - hit.t) - img.at(x, y) * s.height_scale));
        }
    return worst;
}

/// Every edge is used by at most two triangles, in opposite directions (no cracks, no T-junction gaps).
void expect_watertight_interior(const mesh::Mesh& m) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (size_t t = 0; t < m.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e) ++directed[{m.indices[t + size_t(e)], m.indices[t + size_t((e + 1) % 3)]}];
    size_t boundary = 0;
    for (const auto& [edge, count] : directed) {
        EXPECT_EQ(count, 1);
        if (!directed.count({edge.second, edge.first})) ++boundary;
    }
    EXPECT_GT(boundary, 0u);
    // Boundary edges must lie on the map's border (x or z at the extreme).
    const mesh::Bounds b = mesh::compute_bounds(m);
    for (const auto& [edge, count] : directed) {
        if (directed.count({edge.second, edge.first})) continue;
        const glm::vec3 p = m.vertices[edge.first].position, q = m.vertices[edge.second].position;
        const bool on_border = (p.x == b.min.x && q.x == b.min.x) || (p.x == b.max.x && q.x == b.max.x) ||
                               (p.z == b.min.z && q.z == b.min.z) || (p.z == b.max.z && q.z == b.max.z);
        EXPECT_TRUE(on_border) << "open edge inside the terrain: a crack";
    }
}

}  // namespace

TEST(Terrain, DenseGridHasOneVertexPerSampleAndUpFacingTriangles) {
    const maps::ImageF img = hill(33, 17);
    TerrainSettings s;
    TerrainReport rep;
    const mesh::Mesh m = terrain_from_height(img, s, &rep);
    EXPECT_EQ(m.vertices.size(), 33u * 17u);
    EXPECT_EQ(m.triangle_count(), 2u * 32u * 16u);
    EXPECT_EQ(rep.dense_triangles, m.triangle_count());
    EXPECT_EQ(m.vertices[5 * 33 + 7].position.y, img.at(7, 5) * s.height_scale);
    EXPECT_NEAR(m.vertices[0].position.x, -1.0f, 1e-6f);
    EXPECT_NEAR(m.vertices[0].position.z, -0.5f, 1e-6f) << "depth follows the aspect: 2 * 16/32";
    EXPECT_EQ(m.vertices[0].uv, glm::vec2(0.0f, 1.0f)) << "row 0 is the top of the image: v = 1";
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.vertices[m.indices[t]].position, b = m.vertices[m.indices[t + 1]].position,
                        c = m.vertices[m.indices[t + 2]].position;
        EXPECT_GT(glm::cross(b - a, c - a).y, 0.0f);
    }
    EXPECT_TRUE(m.has_tangents);
    // Float rounding of the ray hit (~1e-6 of t) plus the border nudge (1e-4 px times a slope < 0.1/px).
    EXPECT_LT(measured_error(m, img, s), 5e-5f);
    expect_watertight_interior(m);
}

TEST(Terrain, SimplifiedMeshStaysWithinTheErrorBoundWithFewerTriangles) {
    const maps::ImageF img = hill(65, 65);
    TerrainSettings s;
    s.height_scale = 0.5f;
    s.max_error = 0.01f;
    TerrainReport rep;
    const mesh::Mesh m = terrain_from_height(img, s, &rep);
    EXPECT_LT(rep.triangles, rep.dense_triangles / 2) << "a smooth hill needs far fewer triangles";
    EXPECT_LE(rep.max_error, s.max_error);
    // Checked independently of the builder; 1e-5 allows for float rounding in the ray hit.
    EXPECT_LE(measured_error(m, img, s), s.max_error + 1e-5f);
    expect_watertight_interior(m);
    // A flat map collapses to one leaf: a fan of 4 triangles around its centre.
    TerrainReport flat_rep;
    const mesh::Mesh flat = terrain_from_height(maps::ImageF(40, 30, 1, 0.3f), s, &flat_rep);
    EXPECT_EQ(flat.triangle_count(), 4u);
}

TEST(Terrain, RejectsMapsItCannotUse) {
    EXPECT_THROW(terrain_from_height(maps::ImageF(1, 5, 1), {}), Error);
    EXPECT_THROW(terrain_from_height(maps::ImageF(4, 4, 3), {}), Error);
}
