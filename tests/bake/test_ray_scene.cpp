// SPDX-License-Identifier: MIT
// RayScene's batch queries against its one-ray query: packets of 16 with any remainder, first hits, and
// the nearest-to-pivot search over both sides of a point.
#include "bake/ray_scene.h"
#include "mesh/primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace relief;
using namespace relief::bake;

namespace {

/// Horizontal planes (side 4, centred on the y axis) at the given heights, in one mesh.
mesh::Mesh stacked_planes(std::initializer_list<float> heights) {
    mesh::Mesh out;
    for (const float y : heights) {
        mesh::Mesh p = mesh::make_plane(4.0f, 2);
        for (mesh::Vertex& v : p.vertices) v.position.y = y;
        const auto base = std::uint32_t(out.vertices.size());
        for (const std::uint32_t i : p.indices) out.indices.push_back(base + i);
        out.vertices.insert(out.vertices.end(), p.vertices.begin(), p.vertices.end());
    }
    return out;
}

/// Vertical rays from y = 0 upwards at a grid of points, some of them off the planes (misses).
std::vector<Ray> upward_rays(int count, float t_far) {
    std::vector<Ray> rays;
    for (int i = 0; i < count; ++i) {
        // |x| > 2 misses the side-4 planes.
        const float x = count == 1 ? 0.0f : -2.5f + 5.0f * float(i) / float(count - 1);
        rays.push_back({{x, 0.0f, 0.3f}, {0, 1, 0}, 0.0f, t_far});
    }
    return rays;
}

}  // namespace

TEST(RayScene, FirstHitBatchesAgreeWithSingleRaysForAnyCount) {
    const mesh::Mesh m = stacked_planes({0.4f, 0.9f});
    const RayScene scene(m);
    for (const int count : {1, 15, 16, 17, 37}) {
        const std::vector<Ray> rays = upward_rays(count, 2.0f);
        std::vector<RayHit> hits(rays.size());
        scene.intersect_first(rays.data(), hits.data(), rays.size());
        int hit_count = 0;
        for (size_t i = 0; i < rays.size(); ++i) {
            const RayHit one = scene.intersect(rays[i].origin, rays[i].direction, rays[i].t_near, rays[i].t_far);
            ASSERT_EQ(hits[i].hit, one.hit) << "count " << count << ", ray " << i;
            hit_count += one.hit;
            if (!one.hit) continue;
            EXPECT_NEAR(hits[i].t, 0.4f, 1e-5f) << "the first of the two planes";
            // The same point (on a shared edge either triangle may be reported, so compare positions).
            EXPECT_NEAR(glm::distance(scene.position_at(hits[i]), scene.position_at(one)), 0.0f, 1e-5f);
            EXPECT_NEAR(glm::distance(scene.position_at(hits[i]), rays[i].origin + 0.4f * rays[i].direction), 0.0f, 1e-5f);
        }
        if (count >= 15) {
            EXPECT_GT(hit_count, 0);
        }
    }
}

TEST(RayScene, NearestToPivotSearchesBothSidesInOneRay) {
    // Planes at y = 0.2, 0.55 and 0.9 along a ray from y = 0 upwards over [0, 1].
    const mesh::Mesh m = stacked_planes({0.2f, 0.55f, 0.9f});
    const RayScene scene(m);
    const std::vector<Ray> rays = upward_rays(20, 1.0f);
    struct Case {
        float pivot, expected_t;
    };
    // Nearest plane to each pivot: before it (0.2 for 0.3), after it (0.55 for 0.5), past the middle (0.9
    // for 0.8), and the end of the range (nothing beyond 0.9 but 0.9 itself).
    for (const Case c : {Case{0.3f, 0.2f}, Case{0.5f, 0.55f}, Case{0.8f, 0.9f}, Case{1.0f, 0.9f}, Case{0.0f, 0.2f}}) {
        std::vector<float> pivots(rays.size(), c.pivot);
        std::vector<RayHit> hits(rays.size());
        scene.intersect_nearest_to_pivot(rays.data(), pivots.data(), hits.data(), rays.size());
        for (size_t i = 0; i < rays.size(); ++i) {
            const bool over_planes = std::abs(rays[i].origin.x) < 2.0f;
            ASSERT_EQ(hits[i].hit, over_planes) << "pivot " << c.pivot << ", ray " << i;
            if (over_planes) {
                EXPECT_NEAR(hits[i].t, c.expected_t, 1e-5f) << "pivot " << c.pivot << ", ray " << i;
            }
        }
    }
    // A range that stops short of every plane: no hit, whatever the pivot.
    std::vector<Ray> short_rays = rays;
    for (Ray& r : short_rays) r.t_far = 0.15f;
    std::vector<float> pivots(rays.size(), 0.1f);
    std::vector<RayHit> hits(rays.size());
    scene.intersect_nearest_to_pivot(short_rays.data(), pivots.data(), hits.data(), short_rays.size());
    for (const RayHit& h : hits) EXPECT_FALSE(h.hit);
}
