// SPDX-License-Identifier: MIT
// TechniqueScene built from a given mesh and given maps (what the viewer uses for loaded models and maps).
#include "core/error.h"
#include "mesh/primitives.h"
#include "renderer/technique_maps.h"
#include "renderer/techniques/registry.h"
#include "renderer/techniques/truth/truth.h"
#include "tests/support/gl_test.h"
#include "tests/techniques/technique_render.h"

#include <cmath>

using namespace relief;

namespace {

class CustomScene : public test::GlTest {};

double mean_diff(const maps::Image8& a, const maps::Image8& b) { return renderer::measure_error(a, b, 0.05).mean_abs_linear; }

/// A 2x2 quad in the XY plane facing +Z, UVs [0,1]², no normals or tangents (the scene computes them).
mesh::Mesh hand_made_quad() {
    mesh::Mesh m;
    m.name = "quad";
    const glm::vec3 p[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    const glm::vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 4; ++i) m.vertices.push_back({p[i], glm::vec3(0.0f), uv[i], glm::vec4(0.0f)});
    m.indices = {0, 1, 2, 0, 2, 3};
    m.has_uvs = true;
    return m;
}

const std::vector<std::string> kDetailIds = {"bump", "sgbump", "normal", "objnormal", "parallax", "steep", "pom", "relief",
                                             "vs", "gs", "tess", "truth"};

}  // namespace

// A flat given height map makes the modelled surface the mesh itself: every technique equals Phong, as on the
// built-in scenes (same 0.004 linear tolerance as FlatHeightMap in test_techniques.cpp: 8-bit normal map
// encoding and derivative frames' rounding).
TEST_F(CustomScene, TorusWithFlatGivenMapEqualsPhongEverywhere) {
    std::map<std::string, renderer::ParamValues> values = renderer::default_param_values();
    mesh::Mesh torus = mesh::make_builtin("torus");
    torus.has_tangents = false;  // the scene recomputes them
    const renderer::TechniqueScene scene(torus, values.at("scene"), {maps::ImageF(128, 128, 1, 1.0f), {}});
    EXPECT_EQ(scene.mesh_info().uv_tiles, glm::vec2(6.0f, 2.0f)) << "the torus's UVs span [0,6]x[0,2]";
    const maps::Image8 phong = test::render_technique("phong", scene, values, 160, 120);
    for (const std::string& id : kDetailIds) {
        // The truth displaces the given mesh's linear subdivision and shades it with the base's smooth normals
        // turned by what displacement turned its facets by: with a flat map that is Phong's image (its
        // triangles' own normals would be faceted: measured 0.0085 here).
        const double tolerance = 0.004;
        EXPECT_LT(mean_diff(test::render_technique(id, scene, values, 160, 120), phong), tolerance) << id;
    }
}

// The bricks given as the scene's height map reach the relief techniques and the ground truth: they differ from
// Phong far beyond the flat-map tolerance (real relief moves the error by > 0.05 on the built-in scenes).
TEST_F(CustomScene, GivenHeightMapReachesTheReliefAndTheTruth) {
    std::map<std::string, renderer::ParamValues> values = renderer::default_param_values();
    mesh::Mesh torus = mesh::make_builtin("torus");
    const renderer::TechniqueScene scene(torus, values.at("scene"), {renderer::make_brick_heights(128), {}});
    EXPECT_EQ(scene.heights().width, 128);
    const maps::Image8 phong = test::render_technique("phong", scene, values, 160, 120);
    for (const std::string id : {"bump", "pom", "objnormal", "truth"})
        EXPECT_GT(mean_diff(test::render_technique(id, scene, values, 160, 120), phong), 0.01) << id;
}

// The truth mesh is the given mesh subdivided (level 4 at 260 texels per vertex: 16 triangles each) and
// displaced by the given heights,
// p' = p + n*s*(h-1); normals and tangents were computed for the hand-made quad (+Z).
TEST_F(CustomScene, HandMadeQuadTruthFollowsTheGivenHeights) {
    std::map<std::string, renderer::ParamValues> values = renderer::default_param_values();
    maps::ImageF ramp(64, 64, 1);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) ramp.at(x, y) = float(x) / 63.0f;
    const renderer::TechniqueScene scene(hand_made_quad(), values.at("scene"), {ramp, {}});
    ASSERT_TRUE(scene.cpu_mesh().has_tangents);
    EXPECT_EQ(scene.mesh_info().uv_tiles, glm::vec2(1.0f));
    EXPECT_NEAR(scene.cpu_mesh().vertices[0].normal.z, 1.0f, 1e-6f);
    EXPECT_NEAR(scene.cpu_mesh().vertices[0].tangent.x, 1.0f, 1e-5f);
    values.at("truth").set("texels_per_vertex", 260);  // 2,048 texels a triangle: level 4
    values.at("truth").set("refine_rounds", 0);        // the uniform grid alone (refinement: test_truth_sampling)
    const mesh::Mesh truth = renderer::make_displaced_truth_mesh(scene, values.at("truth"));
    EXPECT_EQ(truth.triangle_count(), 2u * 16u);
    EXPECT_EQ(truth.vertices.size(), 25u) << "the shared diagonal's points are shared: a welded 5x5 grid";
    const float s = scene.height_scale();
    float lowest = 0.0f;
    for (const mesh::Vertex& v : truth.vertices) {
        EXPECT_NEAR(v.position.z, s * (scene.sample_height(v.uv) - 1.0f), 1e-6f);
        lowest = std::min(lowest, v.position.z);
    }
    EXPECT_LT(lowest, -0.5f * s) << "u = 1/4 lies low on the ramp (u = 0 wraps to the bright end, GL_REPEAT)";
    EXPECT_EQ(scene.object_normal_map().width, scene.tangent_normal_map().width) << "baked on first use";
    for (const std::string& id : kDetailIds) test::render_technique(id, scene, values, 128, 128);  // no GL error (GlTest)
}

TEST_F(CustomScene, MeshWithoutUvsIsRefused) {
    std::map<std::string, renderer::ParamValues> values = renderer::default_param_values();
    mesh::Mesh m = hand_made_quad();
    m.has_uvs = false;
    EXPECT_THROW(renderer::TechniqueScene(m, values.at("scene")), Error);
}

// The split the viewer uses: the CPU data (prepare_technique_scene) made apart from the GL upload, with the
// ground truth's displaced mesh made ahead by Technique::prepare_mesh. The uploaded scene draws the same picture
// as one made in one step, and the truth's draw takes the prepared mesh instead of making its own.
TEST_F(CustomScene, PreparedDataAndMeshesDrawLikeAOneStepScene) {
    std::map<std::string, renderer::ParamValues> values = renderer::default_param_values();
    values.at("truth").set("texels_per_vertex", 256);
    const renderer::TechniqueScene one_step("sphere", values.at("scene"));
    renderer::TechniqueSceneData data = renderer::prepare_technique_scene("sphere", values.at("scene"), {}, renderer::kNeedsObjectNormal);
    EXPECT_TRUE(data.made_maps.count("object_normal")) << "asked for: baked with the rest";
    EXPECT_FALSE(renderer::prepare_technique_scene("sphere", values.at("scene")).made_maps.count("object_normal")) << "lazy";
    std::optional<renderer::Technique::PreparedMesh> truth = renderer::make_technique("truth")->prepare_mesh(data, values.at("truth"));
    ASSERT_TRUE(truth.has_value());
    EXPECT_EQ(truth->mesh.triangle_count(),
              renderer::make_displaced_truth_mesh(one_step, values.at("truth")).triangle_count());
    EXPECT_FALSE(renderer::make_technique("phong")->prepare_mesh(data, values.at("phong")).has_value()) << "draws the scene's mesh";
    data.prepared_meshes[truth->key] = std::move(truth->mesh);
    const renderer::TechniqueScene prepared(std::move(data));
    EXPECT_EQ(prepared.cache_key(), one_step.cache_key());
    EXPECT_EQ(prepared.object_normal_map().pixels, one_step.object_normal_map().pixels);
    EXPECT_EQ(prepared.prepared_mesh_count(), 1u);
    for (const char* id : {"pom", "objnormal", "truth"}) {
        EXPECT_EQ(test::render_technique(id, prepared, values, 96, 96).pixels, test::render_technique(id, one_step, values, 96, 96).pixels)
            << id;
    }
    EXPECT_EQ(prepared.prepared_mesh_count(), 0u) << "the truth's draw took (and uploaded) the prepared mesh";
}

// A loaded model's height scale is relative to its bounding radius, so the relief looks the same whatever units
// the model was made in (a model in centimetres would otherwise get no visible relief: s tops out at 0.25).
TEST_F(CustomScene, HeightScaleFollowsTheModelsSize) {
    std::map<std::string, renderer::ParamValues> values = renderer::default_param_values();
    const mesh::Mesh unit = hand_made_quad();
    mesh::Mesh big = unit;
    for (mesh::Vertex& v : big.vertices) v.position *= 100.0f;
    const renderer::TechniqueScene small_scene(unit, values.at("scene"), {renderer::make_brick_heights(128), {}});
    const renderer::TechniqueScene big_scene(big, values.at("scene"), {renderer::make_brick_heights(128), {}});
    const float radius = std::sqrt(2.0f);  // the 2x2 quad's bounding radius
    EXPECT_NEAR(small_scene.height_scale(), values.at("scene").get_float("height_scale") * radius, 1e-6f);
    EXPECT_NEAR(big_scene.height_scale(), 100.0f * small_scene.height_scale(), 1e-3f);
    for (const std::string id : {"normal", "pom", "truth"}) {
        const maps::Image8 a = test::render_technique(id, small_scene, values, 128, 128);
        const maps::Image8 b = test::render_technique(id, big_scene, values, 128, 128);
        EXPECT_LT(mean_diff(a, b), 0.002) << id << ": the same picture at 100 times the size";
    }
}
