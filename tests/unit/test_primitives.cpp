// SPDX-License-Identifier: MIT
#include "mesh/primitives.h"
#include "mesh/tangents.h"

#include <gtest/gtest.h>

using namespace relief::mesh;

class Primitives : public ::testing::TestWithParam<std::string> {};

TEST_P(Primitives, HaveUnitNormalsOrthogonalTangentsAndFrontFacingWinding) {
    const Mesh m = make_builtin(GetParam());
    ASSERT_GT(m.triangle_count(), 0u);
    EXPECT_TRUE(m.has_normals && m.has_uvs && m.has_tangents);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-4f);
        EXPECT_NEAR(glm::dot(v.normal, glm::vec3(v.tangent)), 0.0f, 1e-4f);
        EXPECT_EQ(v.tangent.w, 1.0f) << "primitives have no mirrored UVs";
    }
    // Every non-degenerate triangle's geometric normal agrees with its vertex normals (CCW front faces).
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const Vertex& a = m.vertices[m.indices[t]];
        const Vertex& b = m.vertices[m.indices[t + 1]];
        const Vertex& c = m.vertices[m.indices[t + 2]];
        const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
        if (glm::length(n) < 1e-9f) continue;
        EXPECT_GT(glm::dot(n, a.normal + b.normal + c.normal), 0.0f) << "triangle " << t / 3;
    }
}

TEST_P(Primitives, TangentFollowsIncreasingU) {
    const Mesh m = make_builtin(GetParam());
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const Vertex& a = m.vertices[m.indices[t]];
        const Vertex& b = m.vertices[m.indices[t + 1]];
        const Vertex& c = m.vertices[m.indices[t + 2]];
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-8f) continue;
        const glm::vec3 dpdu = ((b.position - a.position) * d2.y - (c.position - a.position) * d1.y) / det;
        if (glm::length(dpdu) < 1e-6f) continue;
        EXPECT_GT(glm::dot(glm::normalize(dpdu), glm::vec3(a.tangent)), 0.5f) << GetParam() << " triangle " << t / 3;
    }
}

INSTANTIATE_TEST_SUITE_P(Builtin, Primitives, ::testing::Values("plane", "sphere", "cube", "torus"));

TEST(Primitives, UnknownNameListsTheValidOnes) {
    try {
        make_builtin("teapot");
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_STREQ(e.what(), "unknown mesh 'teapot' (valid: plane, sphere, cube, torus)");
    }
}
