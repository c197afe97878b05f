// SPDX-License-Identifier: MIT
// High -> low baking: normals (tangent and object space), height, AO, coverage, misses, warnings.
#include "bake/map_baker.h"
#include "bake_test_meshes.h"
#include "core/error.h"
#include "mesh/tangents.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <vector>

using namespace relief;
using namespace relief::bake;

namespace {

template <class F>
std::string test_error(F f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

MapBakeSettings small(int size = 64) {
    MapBakeSettings s;
    s.width = s.height = size;
    s.front_distance = s.back_distance = 0.5f;
    s.dilation = 0;
    return s;
}

glm::vec3 texel_normal(const MapBakeResult& r, int x, int y) {
    return glm::vec3(r.normal.at(x, y, 0), r.normal.at(x, y, 1), r.normal.at(x, y, 2));
}

}  // namespace

TEST(MapBaker, PlaneOntoItselfIsFlatWithZeroHeightAndNoMisses) {
    const mesh::Mesh plane = mesh::make_plane(2.0f, 4);
    MapBakeSettings s = small();
    s.bake_height = true;
    const MapBakeResult r = bake_maps(plane, plane, s);
    EXPECT_EQ(r.report.texels_covered, 64u * 64u) << "the plane's UVs cover [0,1]^2";
    EXPECT_EQ(r.report.texels_missed, 0u);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            EXPECT_NEAR(glm::distance(texel_normal(r, x, y), glm::vec3(0, 0, 1)), 0.0f, 1e-5f);
            EXPECT_NEAR(r.height.at(x, y), 0.0f, 1e-5f);
        }
}

TEST(MapBaker, SlopedHighPolyGivesTheAnalyticTangentSpaceNormalAndHeight) {
    // High: y = 0.1 + 0.2 x over the plane. In the plane's frame (T = +X, B = -Z, N = +Y) its normal
    // (-0.2, 1, 0)/|.| has tangent-space coordinates (-0.2, 0, 1)/|.|; the height is 0.1 + 0.2 x.
    const mesh::Mesh low = mesh::make_plane(2.0f, 2);
    const mesh::Mesh high = test::displaced_plane(8, [](float x, float) { return 0.1f + 0.2f * x; },
                                                  [](float, float) { return glm::vec2(0.2f, 0.0f); });
    MapBakeSettings s = small();
    s.bake_height = true;
    const MapBakeResult r = bake_maps(low, high, s);
    const glm::vec3 expected = glm::normalize(glm::vec3(-0.2f, 0.0f, 1.0f));
    for (int y = 0; y < 64; ++y)
        for (int x = 1; x < 63; ++x) {  // the outermost columns' rays can pass the high-poly's edge
            ASSERT_EQ(r.miss_mask.at(x, y), 0);
            EXPECT_NEAR(glm::distance(texel_normal(r, x, y), expected), 0.0f, 1e-5f) << x << "," << y;
            const float px = (float(x) + 0.5f) / 64.0f * 2.0f - 1.0f;
            EXPECT_NEAR(r.height.at(x, y), 0.1f + 0.2f * px, 1e-5f) << x << "," << y;
        }
    s.normal_space = NormalSpace::Object;
    const MapBakeResult o = bake_maps(low, high, s);
    EXPECT_NEAR(glm::distance(texel_normal(o, 32, 32), glm::normalize(glm::vec3(-0.2f, 1.0f, 0.0f))), 0.0f, 1e-5f);
}

TEST(MapBaker, TangentSpaceDecodesBackToTheHighNormalOnAMirroredLayout) {
    // Left half of the strip has mirrored UVs (tangent.w = -1). Decoding the baked normal with the
    // same frame (the shader's convention) must give the high-poly normal on both halves.
    // Two separate UV islands: the left quad (x in [-1,0]) has u = -x (mirrored), the right one u = x.
    mesh::Mesh low;
    for (int side = 0; side < 2; ++side) {
        mesh::Mesh q = mesh::make_plane(1.0f, 2);
        for (mesh::Vertex& v : q.vertices) {
            v.position.x += side == 0 ? -0.5f : 0.5f;
            v.uv = glm::vec2(std::abs(v.position.x), 0.5f * (0.5f - v.position.z) + (side == 0 ? 0.0f : 0.5f));
        }
        const auto base = std::uint32_t(low.vertices.size());
        low.vertices.insert(low.vertices.end(), q.vertices.begin(), q.vertices.end());
        for (std::uint32_t i : q.indices) low.indices.push_back(base + i);
    }
    low.has_normals = low.has_uvs = true;
    const mesh::Mesh high = test::displaced_plane(8, [](float x, float z) { return 0.1f * x + 0.05f * z; },
                                                  [](float, float) { return glm::vec2(0.1f, 0.05f); });
    mesh::Mesh framed = low;
    mesh::compute_tangents(framed);
    size_t left = 0;
    for (const mesh::Vertex& v : framed.vertices) left += v.tangent.w < 0.0f;
    ASSERT_GT(left, 0u) << "the test needs a mirrored half";
    const glm::vec3 n_high = glm::normalize(glm::vec3(-0.1f, 1.0f, -0.05f));
    // Decode at each triangle's centroid in UV space.
    MapBakeSettings s = small(128);
    const MapBakeResult r = bake_maps(low, high, s);
    int checked = 0;
    for (size_t t = 0; t < framed.indices.size(); t += 3) {
        const mesh::Vertex& a = framed.vertices[framed.indices[t]];
        const mesh::Vertex& b = framed.vertices[framed.indices[t + 1]];
        const mesh::Vertex& c = framed.vertices[framed.indices[t + 2]];
        const glm::vec2 uv = (a.uv + b.uv + c.uv) / 3.0f;
        const int x = int(uv.x * 128.0f), y = int((1.0f - uv.y) * 128.0f);
        const glm::vec3 N = (a.normal + b.normal + c.normal) / 3.0f;
        const glm::vec3 T = (glm::vec3(a.tangent) + glm::vec3(b.tangent) + glm::vec3(c.tangent)) / 3.0f;
        const glm::vec3 decoded = from_tangent_space(texel_normal(r, x, y), N, T, a.tangent.w);
        EXPECT_NEAR(glm::distance(decoded, n_high), 0.0f, 1e-4f) << "triangle " << t / 3 << " w=" << a.tangent.w;
        ++checked;
    }
    EXPECT_EQ(checked, 16);
}

TEST(MapBaker, TangentSpaceRoundTripWithUnnormalisedFrames) {
    const glm::vec3 N(0.1f, 0.9f, 0.2f), T(0.95f, -0.05f, 0.1f);
    for (float w : {1.0f, -1.0f})
        for (glm::vec3 n : {glm::vec3(0, 1, 0), glm::normalize(glm::vec3(0.3f, 0.8f, -0.2f))}) {
            const glm::vec3 t = to_tangent_space(n, N, T, w);
            EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
            EXPECT_NEAR(glm::distance(from_tangent_space(t, N, T, w), n), 0.0f, 1e-5f);
        }
}

TEST(MapBaker, SupersamplingCountsRaysAndAgreesOnSmoothInput) {
    const mesh::Mesh low = mesh::make_uv_sphere(1.0f, 16, 8);
    const mesh::Mesh high = mesh::make_uv_sphere(1.0f, 64, 32);
    MapBakeSettings s = small(32);
    s.front_distance = s.back_distance = 0.2f;
    const MapBakeResult one = bake_maps(low, high, s);
    s.samples_per_texel = 4;
    const MapBakeResult four = bake_maps(low, high, s);
    s.samples_per_texel = 16;
    const MapBakeResult sixteen = bake_maps(low, high, s);
    // One ray (through the low-poly point, both ways) per sample.
    EXPECT_EQ(one.report.rays, one.report.texels_covered);
    EXPECT_EQ(four.report.rays, 4 * four.report.texels_covered);
    EXPECT_EQ(sixteen.report.rays, 16 * sixteen.report.texels_covered);
    float worst = 0.0f;
    for (int y = 2; y < 30; ++y)  // away from the poles
        for (int x = 0; x < 32; ++x) worst = std::max(worst, glm::distance(texel_normal(one, x, y), texel_normal(sixteen, x, y)));
    // The normals vary smoothly: within a texel they differ by less than the texel's angular size
    // (2*pi/32 ~ 0.2 rad) and the averages agree much more closely than that.
    EXPECT_LT(worst, 0.1f);
    EXPECT_EQ(four.report.texels_missed, 0u);
}

TEST(MapBaker, MissesAreMaskedReportedAndFlat) {
    // The high-poly covers only x in [-0.5, 0.5] of the low-poly plane.
    const mesh::Mesh low = mesh::make_plane(2.0f, 2);
    const mesh::Mesh high = mesh::make_plane(1.0f, 2);
    const MapBakeResult r = bake_maps(low, high, small());
    EXPECT_NEAR(r.report.missed_share, 0.75, 0.05) << "3/4 of the UV area sees nothing";
    EXPECT_EQ(r.report.texels_missed, size_t(std::count(r.miss_mask.pixels.begin(), r.miss_mask.pixels.end(), 255)));
    EXPECT_EQ(r.miss_mask.at(2, 2), 255);
    EXPECT_EQ(r.miss_mask.at(32, 32), 0);
    EXPECT_EQ(texel_normal(r, 2, 2), glm::vec3(0, 0, 1));
    EXPECT_FALSE(r.report.warnings.empty());
}

TEST(MapBaker, WarnsAboutOverlappingUvIslands) {
    // Two quads side by side in space with the same UVs (the seed's dice example).
    mesh::Mesh a = mesh::make_plane(1.0f, 1), b = a;
    for (mesh::Vertex& v : a.vertices) v.position.x -= 0.6f;
    for (mesh::Vertex& v : b.vertices) v.position.x += 0.6f;
    mesh::Mesh both = a;
    for (std::uint32_t i : b.indices) both.indices.push_back(i + std::uint32_t(a.vertices.size()));
    both.vertices.insert(both.vertices.end(), b.vertices.begin(), b.vertices.end());
    const MapBakeResult r = bake_maps(both, both, small(32));
    EXPECT_GT(r.report.overlapping_texels, 32u * 32u * 9u / 10u);
    bool warned = false;
    for (const std::string& w : r.report.warnings) warned |= w.find("overlapping UV islands") != std::string::npos;
    EXPECT_TRUE(warned);
    const MapBakeResult single = bake_maps(a, a, small(32));
    EXPECT_EQ(single.report.overlapping_texels, 0u) << "shared edges inside one island are not overlaps";
}

TEST(MapBaker, WarnsAboutHardEdges) {
    const mesh::Mesh cube = mesh::make_cube(1.0f, 1);
    const MapBakeResult r = bake_maps(cube, mesh::make_uv_sphere(0.8f, 32, 16), small(32));
    EXPECT_EQ(r.report.hard_edges, 12u) << "a cube with per-face normals has 12 split edges";
    bool warned = false;
    for (const std::string& w : r.report.warnings) warned |= w.find("hard edges") != std::string::npos;
    EXPECT_TRUE(warned);
    const MapBakeResult smooth = bake_maps(mesh::make_uv_sphere(1.0f, 16, 8), mesh::make_uv_sphere(0.8f, 32, 16), small(32));
    EXPECT_EQ(smooth.report.hard_edges, 0u);
}

TEST(MapBaker, CageRaysRunFromTheCageToTheLowPoly) {
    // Cage = low plane lifted by 0.5; high = plane at +0.3. Rays from the cage hit the high plane first.
    const mesh::Mesh low = mesh::make_plane(2.0f, 2);
    mesh::Mesh cage = low, high = mesh::make_plane(2.0f, 2);
    for (mesh::Vertex& v : cage.vertices) v.position.y += 0.5f;
    for (mesh::Vertex& v : high.vertices) v.position.y += 0.3f;
    MapBakeSettings s = small(16);
    s.cage = &cage;
    s.bake_height = true;
    const MapBakeResult r = bake_maps(low, high, s);
    EXPECT_EQ(r.report.texels_missed, 0u);
    EXPECT_NEAR(r.height.at(8, 8), 0.3f, 1e-5f);
    EXPECT_EQ(r.report.rays, r.report.texels_covered) << "one ray per sample with a cage";
    mesh::Mesh wrong = mesh::make_plane(2.0f, 3);
    s.cage = &wrong;
    try {
        bake_maps(low, high, s);
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind("cage: topology differs from the low-poly", 0), 0u) << e.what();
    }
}

TEST(MapBaker, AmbientOcclusionIsOneInTheOpenAndLowerInAGroove) {
    const mesh::Mesh low = mesh::make_plane(2.0f, 2);
    MapBakeSettings s = small(16);
    s.bake_ambient_occlusion = true;
    s.ao_rays = 64;
    s.ao_distance = 1.0f;
    const MapBakeResult open = bake_maps(low, low, s);
    EXPECT_EQ(open.ambient_occlusion.at(8, 8), 1.0f);
    // A V groove y = |x|: walls at 45 degrees block part of the hemisphere at the bottom.
    const mesh::Mesh groove = test::displaced_plane(16, [](float x, float) { return std::abs(x) - 0.2f; },
                                                    [](float x, float) { return glm::vec2(x < 0 ? -1.0f : 1.0f, 0.0f); });
    s.front_distance = s.back_distance = 1.0f;
    const MapBakeResult g = bake_maps(low, groove, s);
    EXPECT_LT(g.ambient_occlusion.at(7, 8), 0.9f);
    EXPECT_GT(g.ambient_occlusion.at(7, 8), 0.2f);
}

TEST(MapBaker, DilationFillsTheGutterByNTexels) {
    // A quad whose UVs cover only the left half of the map.
    mesh::Mesh low = mesh::make_plane(1.8f, 2);  // inside the high-poly, so that every covered texel hits
    for (mesh::Vertex& v : low.vertices) v.uv.x *= 0.5f;
    MapBakeSettings s = small(32);
    const mesh::Mesh high = test::displaced_plane(4, [](float x, float) { return 0.1f * x; },
                                                  [](float, float) { return glm::vec2(0.1f, 0.0f); });
    s.dilation = 3;
    const MapBakeResult r = bake_maps(low, high, s);
    const glm::vec3 sloped = texel_normal(r, 10, 10);
    ASSERT_GT(glm::distance(sloped, glm::vec3(0, 0, 1)), 0.05f);
    // Coverage reaches column 16 (conservative: the texel straddling u = 0.5 is in); 3 more are filled.
    EXPECT_EQ(r.coverage.at(16, 10), 255);
    EXPECT_EQ(r.coverage.at(17, 10), 0);
    for (int x = 17; x <= 19; ++x) EXPECT_NEAR(glm::distance(texel_normal(r, x, 10), sloped), 0.0f, 1e-4f) << x;
    EXPECT_EQ(texel_normal(r, 20, 10), glm::vec3(0, 0, 1)) << "beyond the dilation: flat";
}

TEST(MapBaker, BadInputIsOneClearError) {
    const mesh::Mesh plane = mesh::make_plane(2.0f, 2);
    mesh::Mesh no_uv = plane;
    no_uv.has_uvs = false;
    EXPECT_THROW(bake_maps(no_uv, plane, small()), Error);
    EXPECT_THROW(bake_maps(mesh::Mesh{}, plane, small()), Error);
    EXPECT_THROW(bake_maps(plane, mesh::Mesh{}, small()), Error);
    MapBakeSettings s = small();
    s.samples_per_texel = 3;
    EXPECT_THROW(bake_maps(plane, plane, s), Error);
    mesh::Mesh flat_uv = plane;
    for (mesh::Vertex& v : flat_uv.vertices) v.uv = glm::vec2(0.5f);
    try {
        bake_maps(flat_uv, plane, small());
        FAIL();
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "low-poly: every UV triangle has zero area (no UV layout to bake into)");
    }
    // Some zero-area UV triangles: a warning, not an error.
    mesh::Mesh partly = plane;
    partly.vertices.push_back(partly.vertices[0]);
    partly.indices.insert(partly.indices.end(), {0, std::uint32_t(partly.vertices.size() - 1), 1});
    partly.vertices.back().uv = partly.vertices[0].uv;
    partly.vertices.back().position += glm::vec3(0.0f, 0.0f, 0.1f);
    const MapBakeResult r = bake_maps(partly, plane, small());
    EXPECT_EQ(r.report.zero_area_uv_triangles, 1u);
}

// The settings' declarations (bake::map_bake_params) are the one source of their defaults and ranges: the
// CLI's flags and the viewer's Bake panel are made from them, and bake_maps checks against them.
TEST(MapBaker, SettingsDeclarationsMatchTheStructAndCheckWithOneLineErrors) {
    const MapBakeSettings defaults;
    ParamValues v = map_bake_values(defaults);
    for (const ParamSpec& p : map_bake_params()) EXPECT_TRUE(v.is_default(p.key)) << p.key << ": the declared default is the struct's";
    v.set_text("samples", "16");
    v.set_text("size", "256");
    v.set_text("rays", "outermost");
    v.set_text("space", "object");
    MapBakeSettings s;
    apply_map_bake_values(v, s);
    EXPECT_EQ(s.samples_per_texel, 16);
    EXPECT_EQ(s.width, 256);
    EXPECT_EQ(s.height, 256);
    EXPECT_EQ(s.ray_mode, RayMode::Outermost);
    EXPECT_EQ(s.normal_space, NormalSpace::Object);
    EXPECT_EQ(map_bake_values(s).to_string(), v.to_string()) << "values -> settings -> values";
    s.samples_per_texel = 3;
    EXPECT_EQ(test_error([&] { check_map_bake_settings(s); }), "samples: must be 1, 4 or 16, not '3'");
    s.samples_per_texel = 4;
    s.height = 9000;
    EXPECT_EQ(test_error([&] { check_map_bake_settings(s); }), "size: must be a whole number in 16..8192, not '9000'");
    s.height = 256;
    s.dilation = -1;
    EXPECT_EQ(test_error([&] { bake_maps(mesh::make_plane(2.0f, 2), mesh::make_plane(2.0f, 2), s); }),
              "dilation: must be a whole number in 0..256, not '-1'");
}

TEST(MapBaker, NearestAndOutermostRayModesPickDifferentLayers) {
    // Two high-poly layers in reach: y = +0.2 (outside) and y = -0.05 (inside, nearer).
    const mesh::Mesh low = mesh::make_plane(2.0f, 2);
    mesh::Mesh high = mesh::make_plane(3.0f, 2), below = high;
    for (mesh::Vertex& v : high.vertices) v.position.y = 0.2f;
    for (mesh::Vertex& v : below.vertices) v.position.y = -0.05f;
    for (std::uint32_t i : below.indices) high.indices.push_back(i + std::uint32_t(high.vertices.size()));
    high.vertices.insert(high.vertices.end(), below.vertices.begin(), below.vertices.end());
    MapBakeSettings s = small(16);
    s.bake_height = true;
    const MapBakeResult nearest = bake_maps(low, high, s);
    EXPECT_NEAR(nearest.height.at(8, 8), -0.05f, 1e-5f);
    EXPECT_EQ(nearest.report.rays, nearest.report.texels_covered) << "one ray through both sides per sample";
    s.ray_mode = RayMode::Outermost;
    const MapBakeResult outer = bake_maps(low, high, s);
    EXPECT_NEAR(outer.height.at(8, 8), 0.2f, 1e-5f);
    EXPECT_EQ(outer.report.rays, outer.report.texels_covered) << "one ray per sample";
}

TEST(MapBaker, CancellingStopsTheBakeWithCancelled) {
    const mesh::Mesh plane = mesh::make_plane(2.0f, 4);
    MapBakeSettings s = small(64);
    std::atomic<int> polls{0};
    s.cancelled = [&] { return ++polls > 3; };  // cancel after a few rows
    EXPECT_THROW(bake_maps(plane, plane, s), Cancelled);
    EXPECT_LT(polls.load(), 64) << "rows after the cancel are skipped without polling again";
    s.cancelled = [] { return false; };
    EXPECT_NO_THROW(bake_maps(plane, plane, s));
}

TEST(MapBaker, EveryTexelIsBakedAtSizesThatDoNotFillThePacketTiles) {
    // Samples go to the rays in tiles of 4x4 samples; sizes that leave partial tiles (and a partial last
    // band of rows) must still bake every texel: the sloped plane's height at each one.
    const mesh::Mesh low = mesh::make_plane(2.0f, 2);
    const mesh::Mesh high = test::displaced_plane(8, [](float x, float) { return 0.1f + 0.2f * x; },
                                                  [](float, float) { return glm::vec2(0.2f, 0.0f); });
    for (const int samples : {1, 4, 16}) {
        MapBakeSettings s = small();
        s.width = 37;
        s.height = 23;
        s.samples_per_texel = samples;
        s.bake_height = true;
        const MapBakeResult r = bake_maps(low, high, s);
        EXPECT_EQ(r.report.texels_covered, 37u * 23u);
        EXPECT_EQ(r.report.rays, size_t(samples) * 37u * 23u);
        for (int y = 0; y < 23; ++y)
            for (int x = 1; x < 36; ++x) {
                ASSERT_EQ(r.miss_mask.at(x, y), 0) << samples << " samples, texel " << x << "," << y;
                const float px = (float(x) + 0.5f) / 37.0f * 2.0f - 1.0f;
                EXPECT_NEAR(r.height.at(x, y), 0.1f + 0.2f * px, 1e-5f) << samples << " samples, texel " << x << "," << y;
            }
    }
}

// What is done with the maps (bake::map_output_params): the declared defaults are MapOutputSettings', a
// DirectX normal map has green negated and says so, and max-miss is a bound on the missed share in percent.
TEST(MapBaker, OutputSettingsGreenAndMissBound) {
    const MapOutputSettings defaults;
    ParamValues v("bake", map_output_params(), "");
    MapOutputSettings s;
    s.bits = 16;
    apply_map_output_values(v, s);
    EXPECT_EQ(s.bits, defaults.bits) << "auto";
    EXPECT_EQ(s.green, defaults.green);
    EXPECT_EQ(s.max_miss_percent, 1.0);
    EXPECT_FALSE(s.keep_partial);
    v.set_text("bits", "32");
    v.set_text("green", "directx");
    v.set_text("keep-partial", "on");
    apply_map_output_values(v, s);
    EXPECT_EQ(s.bits, 32);
    EXPECT_EQ(s.green, maps::GreenAxis::DirectX);
    EXPECT_TRUE(s.keep_partial);
    EXPECT_EQ(test_error([&] { v.set_text("bits", "12"); }), "bits: must be auto, 8, 16 or 32, not '12'");

    MapBakeResult r;
    r.normal = maps::ImageF(2, 1, 3, 0.0f);
    r.normal.pixels = {0.1f, 0.2f, 0.97f, -0.3f, -0.4f, 0.86f};
    const maps::Map gl = baked_normal_map(r, maps::GreenAxis::OpenGL),
                    dx = baked_normal_map(r, maps::GreenAxis::DirectX);
    EXPECT_EQ(gl.kind, maps::MapKind::Normal);
    EXPECT_EQ(gl.image.pixels, r.normal.pixels);
    EXPECT_EQ(dx.green, maps::GreenAxis::DirectX);
    EXPECT_EQ(dx.image.pixels, (std::vector<float>{0.1f, -0.2f, 0.97f, -0.3f, 0.4f, 0.86f}));

    MapBakeReport rep;
    rep.missed_share = 0.01;
    EXPECT_FALSE(missed_too_much(rep, 1.0)) << "exactly at the bound passes";
    rep.missed_share = 0.0101;
    EXPECT_TRUE(missed_too_much(rep, 1.0));
    EXPECT_FALSE(missed_too_much(rep, 100.0));
}

// A cage whose rays run far from the low-poly normal is reported with the share of the UV area: a cage lifted
// straight up (rays along the normal) has none; one lifted and pushed sideways (rays 80 degrees off the normal,
// beyond kCageDivergenceDegrees) is skewed at every texel; one under the low-poly (rays from inside) too.
TEST(MapBaker, SkewedCageIsWarnedWithTheShareOfTexels) {
    const mesh::Mesh low = mesh::make_plane(2.0f, 2), high = [] {
        mesh::Mesh h = mesh::make_plane(4.0f, 2);
        for (mesh::Vertex& v : h.vertices) v.position.y += 0.1f;
        return h;
    }();
    MapBakeSettings s = small();
    s.back_distance = 0.5f;
    const auto bake_with = [&](glm::vec3 offset) {
        mesh::Mesh cage = low;
        for (mesh::Vertex& v : cage.vertices) v.position += offset;
        s.cage = &cage;
        return bake_maps(low, high, s).report;
    };
    const MapBakeReport straight = bake_with({0.0f, 0.3f, 0.0f});
    EXPECT_EQ(straight.cage_divergent_texels, 0u);
    for (const std::string& w : straight.warnings) EXPECT_EQ(w.find("cage rays"), std::string::npos) << w;
    const float sideways = 0.3f * std::tan(glm::radians(80.0f));
    const MapBakeReport skewed = bake_with({sideways, 0.3f, 0.0f});
    EXPECT_EQ(skewed.cage_divergent_texels, skewed.texels_covered);
    bool warned = false;
    for (const std::string& w : skewed.warnings)
        warned |= w.find(std::to_string(skewed.texels_covered) +
                         " texels (100.00% of the UV area) have cage rays more than 60 degrees") != std::string::npos;
    EXPECT_TRUE(warned) << skewed.summary();
    // Just inside the bound (50 degrees) is not skewed.
    EXPECT_EQ(bake_with({0.3f * std::tan(glm::radians(50.0f)), 0.3f, 0.0f}).cage_divergent_texels, 0u);
    EXPECT_EQ(bake_with({0.0f, -0.3f, 0.0f}).cage_divergent_texels, skewed.texels_covered)
        << "a cage inside the low-poly";
}

// The gutter holds copies of the nearest island texel, never means: where the dilation fronts of two islands
// meet, a mean would draw a line of a third value (the "ghost line" a mipmapped sample shows).
TEST(MapBaker, DilationCopiesTheNearestIslandTexelWithoutGhostLines) {
    const int w = 48, h = 24;
    maps::ImageF img(w, h, 1, 0.0f);
    maps::Image8 valid(w, h, 1, 0);
    // Two disc islands with distinct values per texel (so "nearest" is checkable), far apart.
    const auto in_disc = [](int x, int y, int cx, int cy, int r) {
        return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r;
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (in_disc(x, y, 10, 12, 7) || in_disc(x, y, 37, 11, 6)) {
                valid.at(x, y) = 255;
                img.at(x, y) = float(x < 24 ? 1000 : 2000) + float(y * w + x);
            }
    const maps::ImageF before = img;
    const maps::Image8 islands = valid;
    bake::dilate(img, valid, 64);
    int checked = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (islands.at(x, y)) {
                ASSERT_EQ(img.at(x, y), before.at(x, y)) << "an island texel changed";
                continue;
            }
            long long best = -1;
            std::vector<float> nearest;
            for (int sy = 0; sy < h; ++sy)
                for (int sx = 0; sx < w; ++sx) {
                    if (!islands.at(sx, sy)) continue;
                    const long long d = (sx - x) * (sx - x) + (sy - y) * (sy - y);
                    if (best < 0 || d < best) best = d, nearest.clear();
                    if (d == best) nearest.push_back(before.at(sx, sy));
                }
            EXPECT_NE(std::find(nearest.begin(), nearest.end(), img.at(x, y)), nearest.end())
                << "gutter texel " << x << "," << y << " = " << img.at(x, y)
                << " is not the value of its nearest island texel";
            ++checked;
        }
    EXPECT_GT(checked, w * h / 2);
}

// A cage that dips under the high-poly loses the detail above it: the share of such texels is warned about.
TEST(MapBaker, CageCrossingTheHighPolyIsWarnedWithTheShareOfTexels) {
    const mesh::Mesh low = mesh::make_plane(2.0f, 2);
    // The high-poly: y = 0.4 over x < 0, 0.1 over x > 0 (a step).
    const mesh::Mesh high = test::displaced_plane(
        64, [](float x, float) { return x < 0.0f ? 0.4f : 0.1f; }, [](float, float) { return glm::vec2(0.0f); });
    MapBakeSettings s = small(32);
    s.back_distance = 0.5f;
    const auto bake_with_cage_at = [&](float y) {
        mesh::Mesh cage = low;
        for (mesh::Vertex& v : cage.vertices) v.position.y += y;
        s.cage = &cage;
        return bake_maps(low, high, s).report;
    };
    const MapBakeReport above = bake_with_cage_at(0.5f);
    EXPECT_EQ(above.cage_crossing_texels, 0u);
    for (const std::string& w : above.warnings) EXPECT_EQ(w.find("start inside the high-poly"), std::string::npos) << w;
    const MapBakeReport crossing = bake_with_cage_at(0.3f);  // under the left half's surface
    const double share = double(crossing.cage_crossing_texels) / double(crossing.texels_covered);
    EXPECT_NEAR(share, 0.5, 0.05) << crossing.summary();
    bool warned = false;
    for (const std::string& w : crossing.warnings)
        warned |= w.find("% of the UV area) have cage rays that start inside the high-poly") != std::string::npos;
    EXPECT_TRUE(warned) << crossing.summary();
}

// Curvature baked from the high-poly: a sphere of radius R with its true normals has mean curvature 1/R at every
// hit (the vertex estimate is exact there), a plane 0; the map to save shows 1/R at radius R/2 as 0.75.
TEST(MapBaker, CurvatureOfASphereIsOneOverItsRadius) {
    const mesh::Mesh low = mesh::make_uv_sphere(0.95f, 48, 24), high = mesh::make_uv_sphere(1.0f, 96, 48);
    const mesh::Mesh big = mesh::make_uv_sphere(2.0f, 32, 16);
    const std::vector<float> k2 = high_poly_vertex_curvature(big);
    for (std::uint32_t v : big.indices) ASSERT_NEAR(k2[v], 0.5f, 1e-4f) << "vertex " << v;  // (unused vertices: 0)
    MapBakeSettings s = small(32);
    s.front_distance = s.back_distance = 0.2f;
    s.bake_normals = false;
    s.bake_curvature = true;
    const MapBakeResult r = bake_maps(low, high, s);
    ASSERT_EQ(r.curvature.width, 32);
    size_t hits = 0;
    for (size_t i = 0; i < r.curvature.pixels.size(); ++i) {
        if (!r.coverage.pixels[i] || r.miss_mask.pixels[i]) continue;
        EXPECT_NEAR(r.curvature.pixels[i], 1.0f, 1e-3f) << i;
        ++hits;
    }
    EXPECT_GT(hits, 500u);
    EXPECT_NEAR(baked_curvature_map(r, 0.5f).image.at(16, 16), 0.75f, 1e-3f);
    // A plane is flat: 0, and 0.5 in the map whatever the radius.
    const mesh::Mesh plane = mesh::make_plane(2.0f, 2);
    const MapBakeResult flat = bake_maps(plane, plane, s);
    EXPECT_EQ(flat.curvature.at(16, 16), 0.0f);
    EXPECT_EQ(baked_curvature_map(flat, 3.0f).image.at(16, 16), 0.5f);
}
