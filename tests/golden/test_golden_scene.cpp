// SPDX-License-Identifier: MIT
// Golden images of the foundation's built-in scene (relief render --scene X --shading Y).
#include "mesh/primitives.h"
#include "renderer/basic_scene.h"
#include "tests/support/gl_test.h"
#include "tests/support/golden.h"

using namespace relief;

namespace {

// llvmpipe renders byte-identically across runs and thread counts, so on this machine every case matches
// exactly. The slack below (3 codes on at most 0.5% of the pixels, mean 0.25) is for other rasterisers,
// which round differently on triangle edges and in pow(); a changed light or material moves far more
// pixels than that (see HarnessDetectsAChangedLight).
constexpr test::GoldenTolerance kSceneTolerance{.pixel_threshold = 3, .max_share = 0.5, .max_mean = 0.25};

struct SceneCase {
    const char* name;
    const char* mesh;
    renderer::BasicShading shading;
    int width, height;
};

const SceneCase kCases[] = {
    {"sphere_blinn_phong", "sphere", renderer::BasicShading::BlinnPhong, 160, 160},
    {"sphere_phong", "sphere", renderer::BasicShading::Phong, 160, 160},
    {"sphere_flat", "sphere", renderer::BasicShading::Flat, 160, 160},
    {"plane_flat", "plane", renderer::BasicShading::Flat, 192, 128},
    {"cube_blinn_phong", "cube", renderer::BasicShading::BlinnPhong, 160, 160},
    {"torus_blinn_phong", "torus", renderer::BasicShading::BlinnPhong, 192, 128},
};

void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.name; }

class GoldenScene : public test::GlTest, public ::testing::WithParamInterface<SceneCase> {};

maps::Image8 render(const SceneCase& c, const renderer::SceneView& view) {
    const renderer::ShaderLibrary shaders{renderer::default_shader_root()};
    return renderer::render_basic_scene(shaders, mesh::make_builtin(c.mesh), view, c.shading, c.width, c.height);
}

}  // namespace

TEST_P(GoldenScene, MatchesReference) {
    const SceneCase& c = GetParam();
    EXPECT_TRUE(test::matches_golden("scene", c.name, render(c, renderer::builtin_view(c.mesh)), kSceneTolerance));
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenScene, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

class GoldenHarness : public test::GlTest {};

// The harness must be able to fail: the same scene with the light moved by 20 degrees is judged against the
// unchanged reference by the same rule and must be rejected.
TEST_F(GoldenHarness, HarnessDetectsAChangedLight) {
    const SceneCase& c = kCases[0];
    renderer::SceneView view = renderer::builtin_view(c.mesh);
    const glm::vec3 d = view.light.direction;
    const float a = glm::radians(20.0f);
    view.light.direction = glm::vec3(d.x * std::cos(a) - d.z * std::sin(a), d.y, d.x * std::sin(a) + d.z * std::cos(a));
    const maps::Image8 moved = render(c, view);
    const maps::Image8 original = render(c, renderer::builtin_view(c.mesh));
    const maps::CompareResult r = maps::compare_images(original, moved, {kSceneTolerance.pixel_threshold});
    EXPECT_FALSE(test::within_tolerance(r, kSceneTolerance)) << maps::describe(r, {kSceneTolerance.pixel_threshold});
    EXPECT_GT(r.share_over, 0.05) << "a 20-degree light change should move many pixels";
}

TEST_F(GoldenHarness, MissingReferenceIsReportedAsSuch) {
    const maps::Image8 img(8, 8, 4, 128);
    const ::testing::AssertionResult r = test::matches_golden("_selftest", "no_such_case", img, kSceneTolerance);
    EXPECT_FALSE(r);
    EXPECT_NE(std::string(r.message()).find("missing reference"), std::string::npos) << r.message();
}

TEST_F(GoldenHarness, MissingOutputIsReportedAsSuch) {
    const ::testing::AssertionResult r = test::matches_golden("_selftest", "empty", maps::Image8{}, kSceneTolerance);
    EXPECT_FALSE(r);
    EXPECT_NE(std::string(r.message()).find("missing output"), std::string::npos) << r.message();
}

TEST_F(GoldenHarness, RendersAreDeterministic) {
    const SceneCase& c = kCases[4];
    EXPECT_EQ(render(c, renderer::builtin_view(c.mesh)).pixels, render(c, renderer::builtin_view(c.mesh)).pixels);
}
