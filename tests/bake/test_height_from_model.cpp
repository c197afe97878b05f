// SPDX-License-Identifier: MIT
// Height from a model, ray-casting method (b): framing, analytic heights, quantisation.
#include "bake/height_from_model.h"
#include "bake_test_meshes.h"
#include "core/error.h"

#include <gtest/gtest.h>

using namespace relief;
using namespace relief::bake;

TEST(HeightView, FromAboveFitsTheModelWithOnePercentPadding) {
    const mesh::Mesh p = test::make_pyramid();
    const HeightView v = fit_height_view(p, {0, -1, 0}, 128);
    EXPECT_NEAR(v.extent, 2.0f * 1.01f, 1e-5f);
    EXPECT_NEAR(glm::distance(v.right, glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(v.up, glm::vec3(0, 0, -1)), 0.0f, 1e-6f) << "row 0 (top) is -Z, like the plane's v";
    EXPECT_NEAR(v.far_depth - v.near_depth, 1.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(v.center, glm::vec3(0, 0.5f, 0)), 0.0f, 1e-6f);
}

TEST(HeightView, RejectsBadArguments) {
    const mesh::Mesh p = test::make_pyramid();
    EXPECT_THROW(fit_height_view(p, {0, -1, 0}, 15), Error);
    EXPECT_THROW(fit_height_view(p, {0, -1, 0}, 8193), Error);
    EXPECT_THROW(fit_height_view(p, {0, 0, 0}, 64), Error);
    EXPECT_THROW(fit_height_view(mesh::Mesh{}, {0, -1, 0}, 64), Error);
    EXPECT_NO_THROW(fit_height_view(p, {0, -1, 0}, 16));
}

TEST(RayCastHeight, PyramidMatchesItsAnalyticHeight) {
    const mesh::Mesh p = test::make_pyramid();
    const HeightView v = fit_height_view(p, {0, -1, 0}, 128);
    const HeightMap map = ray_cast_height_map(p, v);
    size_t checked = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            const glm::vec3 q = v.pixel_point(float(x), float(y));
            const bool inside = std::max(std::abs(q.x), std::abs(q.z)) < 0.999f;
            if (std::max(std::abs(q.x), std::abs(q.z)) > 1.001f) {
                EXPECT_EQ(map.hit.at(x, y), 0) << x << "," << y;
            }
            if (!inside) continue;
            ASSERT_EQ(map.hit.at(x, y), 255) << x << "," << y;
            // Planar faces: only float rounding separates the ray hit from the analytic height.
            EXPECT_NEAR(map.height.at(x, y), 1.0f - std::max(std::abs(q.x), std::abs(q.z)), 1e-5f) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 15000u);
}

TEST(RayCastHeight, HemisphereMatchesItsAnalyticHeight) {
    const mesh::Mesh h = test::make_hemisphere();
    const HeightView v = fit_height_view(h, {0, -1, 0}, 128);
    const HeightMap map = ray_cast_height_map(h, v);
    float worst = 0.0f;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            const glm::vec3 q = v.pixel_point(float(x), float(y));
            const float r2 = q.x * q.x + q.z * q.z;
            if (r2 > 0.81f) continue;  // near the rim a tiny chord error becomes a large height error
            ASSERT_EQ(map.hit.at(x, y), 255);
            worst = std::max(worst, std::abs(map.height.at(x, y) - std::sqrt(1.0f - r2)));
        }
    // 96x48 facets: the chord error is 1 - cos(pi/96) = 5.4e-4 along each grid direction, at most about
    // twice that inside a quad; seen vertically at r <= 0.9 it grows by up to 1/sqrt(1-0.81) = 2.3:
    // 2.5e-3, so 3e-3 bounds it.
    EXPECT_LT(worst, 3e-3f);
    EXPECT_GT(worst, 0.0f);
}

TEST(RayCastHeight, AnyDirectionSeesTheFacingSide) {
    // Looking along -X at the pyramid, only its +X face is seen: x = 1 - y there, the depth range is
    // x in [-1, 1], so h = (1 + x)/2 = 1 - y/2.
    const mesh::Mesh p = test::make_pyramid();
    const HeightView v = fit_height_view(p, {-1, 0, 0}, 64);
    EXPECT_NEAR(glm::distance(v.up, glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
    const HeightMap map = ray_cast_height_map(p, v);
    size_t checked = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const glm::vec3 q = v.pixel_point(float(x), float(y));
            if (q.y <= 0.01f || q.y >= 0.99f || std::abs(q.z) >= 1.0f - q.y - 0.01f) continue;
            ASSERT_EQ(map.hit.at(x, y), 255) << x << "," << y;
            EXPECT_NEAR(map.height.at(x, y), 1.0f - 0.5f * q.y, 1e-5f);
            ++checked;
        }
    EXPECT_GT(checked, 300u);
}

TEST(HeightQuantise, LevelsNeutralAndBitDepths) {
    EXPECT_EQ(height_level(0.0f, 8), 0u);
    EXPECT_EQ(height_level(1.0f, 8), 255u);
    EXPECT_EQ(height_level(0.5f, 8), 128u);
    EXPECT_EQ(height_level(1.0f, 16), 65535u);
    EXPECT_EQ(neutral_level(8), 127u) << "the seed's neutral value";
    EXPECT_EQ(neutral_level(16), 32767u);
    HeightMap map{maps::ImageF(2, 1, 1, 0.0f), maps::Image8(2, 1, 1, 0)};
    map.height.at(0, 0) = 0.25f;
    map.hit.at(0, 0) = 255;
    const maps::Image8 q8 = quantise_height8(map);
    EXPECT_EQ(q8.at(0, 0), 64);
    EXPECT_EQ(q8.at(1, 0), 127) << "a miss gets the neutral level";
    const maps::Image16 q16 = quantise_height16(map);
    EXPECT_EQ(q16.at(0, 0), 16384);
    EXPECT_EQ(q16.at(1, 0), 32767);
}

TEST(RayCastHeight, ShortRayDistanceMissesFarSurfaces) {
    // The seed's ray distance d: a segment mid +- d only sees surfaces within it.
    const mesh::Mesh p = test::make_pyramid();
    const HeightView v = fit_height_view(p, {0, -1, 0}, 64);
    const HeightMap full = ray_cast_height_map(p, v);
    const HeightMap shortened = ray_cast_height_map(p, v, 0.25f);  // depths 0.25..0.75 below the apex level
    EXPECT_LT(shortened.hit_count(), full.hit_count());
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            if (shortened.hit.at(x, y)) {
                const glm::vec3 q = v.pixel_point(float(x), float(y));
                const float height = 1.0f - std::max(std::abs(q.x), std::abs(q.z));  // world y of the surface
                EXPECT_NEAR(shortened.height.at(x, y), (height - 0.25f) / 0.5f, 1e-4f);
            }
}
