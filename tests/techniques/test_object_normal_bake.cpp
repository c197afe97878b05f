// SPDX-License-Identifier: MIT
// The scene's object-space normal map (renderer::bake_object_normals, for the objnormal pane) and the
// baker's object-space bake (`relief bake normals --space object`) rasterise the UV layout with one
// rasteriser (bake/uv_layout.h): baked from a flat tangent-space map, the scene's map must cover exactly the
// texels the baker covers and agree with the baker's normals there.
#include "bake/map_baker.h"
#include "maps/normal_encoding.h"
#include "mesh/primitives.h"
#include "mesh/tangents.h"
#include "renderer/technique_maps.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace relief;

namespace {

glm::vec3 decode(const maps::Image8& img, int x, int y) {
    return {maps::decode_normal_component(img.at(x, y, 0)), maps::decode_normal_component(img.at(x, y, 1)),
            maps::decode_normal_component(img.at(x, y, 2))};
}

}  // namespace

TEST(ObjectNormalBake, SceneMapCoversTheBakersTexelsAndAgreesWithTheBake) {
    for (const char* name : {"sphere", "cube", "torus"}) {
        SCOPED_TRACE(name);
        mesh::Mesh m = mesh::make_builtin(name);
        if (!m.has_tangents) mesh::compute_tangents(m);
        constexpr int kSize = 64;
        const maps::Image8 flat(kSize, kSize, 3, 0);
        maps::Image8 tangent_flat = flat;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                tangent_flat.at(x, y, 0) = tangent_flat.at(x, y, 1) = maps::encode_normal_component(0.0f);
                tangent_flat.at(x, y, 2) = maps::encode_normal_component(1.0f);
            }
        const maps::Image8 scene = renderer::bake_object_normals(m, tangent_flat, glm::vec2(1.0f));
        ASSERT_EQ(scene.width, kSize);

        bake::MapBakeSettings s;
        s.width = s.height = kSize;
        s.normal_space = bake::NormalSpace::Object;
        s.dilation = 0;
        const bake::MapBakeResult baked = bake::bake_maps(m, m, s);  // the mesh onto itself: its own normals

        int covered = 0, disagreeing = 0, coverage_mismatch = 0;
        double worst = 0.0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const glm::vec3 ours = glm::normalize(decode(scene, x, y));
                if (baked.coverage.at(x, y, 0) == 0) {
                    // Outside the layout the scene's map keeps its +Z fill (code 128, 128, 255).
                    if (scene.at(x, y, 0) != 128 || scene.at(x, y, 1) != 128 || scene.at(x, y, 2) != 255)
                        ++coverage_mismatch;
                    continue;
                }
                ++covered;
                const glm::vec3 theirs = glm::normalize(
                    glm::vec3(baked.normal.at(x, y, 0), baked.normal.at(x, y, 1), baked.normal.at(x, y, 2)));
                const double degrees = glm::degrees(std::acos(std::clamp(double(glm::dot(ours, theirs)), -1.0, 1.0)));
                worst = std::max(worst, degrees);
                if (degrees > 2.0) ++disagreeing;  // 8-bit codes: ~0.5 deg; ray hits a hair off the texel centre
            }
        EXPECT_GT(covered, kSize * kSize / 4);
        EXPECT_EQ(coverage_mismatch, 0) << "texels the baker leaves out but the scene's map wrote";
        EXPECT_EQ(disagreeing, 0) << "worst " << worst << " deg over " << covered << " texels";
    }
}
