// SPDX-License-Identifier: MIT
// Height Maker method (a), the depth buffer, against analytic heights and against method (b), ray casting.
#include "bake/height_from_model.h"
#include "bake_test_meshes.h"
#include "renderer/depth_height_map.h"
#include "tests/support/gl_test.h"

using namespace relief;
using namespace relief::bake;

namespace {

class DepthHeight : public test::GlTest {
protected:
    renderer::ShaderLibrary shaders{renderer::default_shader_root()};
};

/// Largest level difference where both methods hit, and how many pixels only one of them hit.
struct Agreement {
    int max_level_difference = 0;
    size_t both = 0, only_one = 0;
};
Agreement compare(const HeightMap& a, const HeightMap& b, int bits) {
    Agreement r;
    for (size_t i = 0; i < a.hit.pixels.size(); ++i) {
        if (a.hit.pixels[i] && b.hit.pixels[i]) {
            ++r.both;
            const int la = int(height_level(a.height.pixels[i], bits)), lb = int(height_level(b.height.pixels[i], bits));
            r.max_level_difference = std::max(r.max_level_difference, std::abs(la - lb));
        } else if (a.hit.pixels[i] != b.hit.pixels[i]) {
            ++r.only_one;
        }
    }
    return r;
}

}  // namespace

TEST_F(DepthHeight, PyramidMatchesItsAnalyticHeight) {
    const mesh::Mesh p = test::make_pyramid();
    const HeightView v = fit_height_view(p, {0, -1, 0}, 128);
    const HeightMap map = renderer::render_depth_height_map(shaders, p, v);
    size_t checked = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            const glm::vec3 q = v.pixel_point(float(x), float(y));
            const float r = std::max(std::abs(q.x), std::abs(q.z));
            if (r > 1.001f) {
                EXPECT_EQ(map.hit.at(x, y), 0);
            }
            if (r > 0.99f) continue;
            ASSERT_EQ(map.hit.at(x, y), 255) << x << "," << y;
            // 16-bit levels: half a level is 7.6e-6; the rasteriser's depth interpolation adds ~1e-6.
            EXPECT_NEAR(map.height.at(x, y), 1.0f - r, 2e-5f) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 15000u);
}

TEST_F(DepthHeight, AgreesWithRayCastingWithinOneLevelWhereBothHit) {
    for (const mesh::Mesh& m : {test::make_pyramid(), test::make_hemisphere(48, 24)}) {
        for (glm::vec3 dir : {glm::vec3(0, -1, 0), glm::normalize(glm::vec3(-1, -2, 0.5f))}) {
            const HeightView v = fit_height_view(m, dir, 128);
            const HeightMap gpu = renderer::render_depth_height_map(shaders, m, v);
            const HeightMap rays = ray_cast_height_map(m, v);
            for (int bits : {8, 16}) {
                const Agreement a = compare(gpu, rays, bits);
                EXPECT_GT(a.both, 128u * 128u / 4u);
                EXPECT_LE(a.max_level_difference, 1) << bits << " bits";
                // Coverage differs only on silhouette pixels whose centre grazes an edge.
                EXPECT_LT(a.only_one, a.both / 100) << bits << " bits";
            }
        }
    }
}
