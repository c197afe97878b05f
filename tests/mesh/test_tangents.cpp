// SPDX-License-Identifier: MIT
// compute_tangents (MikkTSpace-compatible) and the seed's per-triangle basis.
#include "mesh/primitives.h"
#include "mesh/tangents.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace relief::mesh;

namespace {

Vertex vtx(glm::vec3 p, glm::vec2 uv, glm::vec3 n = glm::vec3(0, 0, 1)) {
    Vertex v;
    v.position = p;
    v.normal = n;
    v.uv = uv;
    return v;
}

/// Strip in the XY plane (normal +Z), x in [-1,1], y in [0,1], `cols` quads per half; u = |x| mirrors the
/// left half onto the right one, v = y. The seam column x = 0 is shared by both halves.
Mesh mirrored_strip(int cols) {
    Mesh m;
    const int n = 2 * cols;
    for (int j = 0; j <= 1; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = -1.0f + 2.0f * float(i) / float(n);
            m.vertices.push_back(vtx({x, float(j), 0.0f}, {std::abs(x), float(j)}));
        }
    const auto at = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int i = 0; i < n; ++i) {
        m.indices.insert(m.indices.end(), {at(i, 0), at(i + 1, 0), at(i + 1, 1)});
        m.indices.insert(m.indices.end(), {at(i, 0), at(i + 1, 1), at(i, 1)});
    }
    m.has_normals = m.has_uvs = true;
    return m;
}

Mesh unwelded(const Mesh& m) {
    Mesh out = m;
    out.vertices.clear();
    out.indices.clear();
    for (std::uint32_t i : m.indices) {
        out.indices.push_back(std::uint32_t(out.vertices.size()));
        out.vertices.push_back(m.vertices[i]);
    }
    return out;
}

glm::vec3 bitangent(const Vertex& v) { return v.tangent.w * glm::cross(v.normal, glm::vec3(v.tangent)); }

}  // namespace

TEST(Tangents, PlaneTangentIsPlusUAndBitangentPlusV) {
    const Mesh m = make_plane(2.0f, 4);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
        EXPECT_EQ(v.tangent.w, 1.0f);
        EXPECT_NEAR(glm::distance(bitangent(v), glm::vec3(0, 0, -1)), 0.0f, 1e-6f) << "make_plane: v runs along -Z";
    }
}

TEST(Tangents, MirroredHalfGetsNegativeHandednessAndSeamVerticesSplit) {
    Mesh m = mirrored_strip(3);
    const size_t before = m.vertices.size();
    compute_tangents(m);
    // The 2 seam vertices (x = 0) carry both orientations, so each is split once.
    EXPECT_EQ(m.vertices.size(), before + 2);
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        float cx = 0.0f;
        for (int k = 0; k < 3; ++k) cx += m.vertices[m.indices[t + k]].position.x / 3.0f;
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = m.vertices[m.indices[t + k]];
            if (cx < 0.0f) {
                EXPECT_EQ(v.tangent.w, -1.0f) << "triangle " << t / 3 << " is on the mirrored half";
                EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), glm::vec3(-1, 0, 0)), 0.0f, 1e-6f);
            } else {
                EXPECT_EQ(v.tangent.w, 1.0f) << "triangle " << t / 3;
                EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
            }
            // On both halves the reconstructed bitangent is +v (= +Y here).
            EXPECT_NEAR(glm::distance(bitangent(v), glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
        }
    }
}

TEST(Tangents, CylinderTangentIsTheAnalyticAroundDirection) {
    // Cylinder of radius 1 around Y, u = phi / 2pi, v = y. Every face's dP/du is a horizontal chord and the
    // vertex normal is horizontal and radial, so the chord's projection onto the tangent plane is exactly
    // the analytic dP/du direction (cos phi, 0, -sin phi): only float rounding separates them.
    const int segments = 24, rows = 3;
    Mesh m;
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= segments; ++i) {
            const float u = float(i) / float(segments), phi = 2.0f * std::numbers::pi_v<float> * u;
            const glm::vec3 n(std::sin(phi), 0.0f, std::cos(phi));
            m.vertices.push_back(vtx(n + glm::vec3(0, float(j) / float(rows), 0), {u, float(j) / float(rows)}, n));
        }
    const auto at = [&](int i, int j) { return std::uint32_t(j * (segments + 1) + i); };
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < segments; ++i) {
            m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    m.has_normals = m.has_uvs = true;
    compute_tangents(m);
    for (const Vertex& v : m.vertices) {
        const float phi = 2.0f * std::numbers::pi_v<float> * v.uv.x;
        const glm::vec3 analytic(std::cos(phi), 0.0f, -std::sin(phi));
        EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), analytic), 0.0f, 1e-5f) << "u=" << v.uv.x << " v=" << v.uv.y;
        EXPECT_EQ(v.tangent.w, 1.0f);
        EXPECT_NEAR(glm::distance(bitangent(v), glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
    }
}

TEST(Tangents, SphereTangentConvergesToTheLongitudeDirection) {
    // On a sphere the angle weights around a vertex are not symmetric, so the discrete tangent tilts
    // towards the meridian by about half a segment angle; it converges as the grid is refined.
    float previous = 1.0f;
    for (int segments : {16, 32, 64}) {
        const Mesh m = make_uv_sphere(1.0f, segments, segments / 2);
        float worst = 0.0f;
        for (const Vertex& v : m.vertices) {
            if (std::abs(v.position.y) > 0.95f) continue;  // near the poles the longitude is ill-defined
            const float phi = 2.0f * std::numbers::pi_v<float> * v.uv.x;
            worst = std::max(worst, glm::distance(glm::vec3(v.tangent), glm::vec3(std::cos(phi), 0.0f, -std::sin(phi))));
            EXPECT_EQ(v.tangent.w, 1.0f);
        }
        EXPECT_LT(worst, 0.7f * previous) << segments << " segments";
        EXPECT_LT(worst, 3.0f / float(segments)) << "about half the segment angle (pi/segments), with margin";
        previous = worst;
    }
}

TEST(Tangents, WeightsFaceTangentsByCornerAngle) {
    // Two triangles meet at O with corner angles 90 and 45 degrees; their face tangents are +X and
    // (1,1)/sqrt2. MikkTSpace weights by angle: atan2(pi/4*s, pi/2 + pi/4*s) with s = 1/sqrt2 = 14.64
    // degrees (area or uniform weighting would give 22.5).
    Mesh m;
    m.vertices = {vtx({0, 0, 0}, {0, 0}), vtx({1, 0, 0}, {1, 0}), vtx({0, 1, 0}, {0, 1}), vtx({-1, 1, 0}, {-1, 2})};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.has_normals = m.has_uvs = true;
    compute_tangents(m);
    const float s = std::sqrt(0.5f), q = std::numbers::pi_v<float> / 4.0f;
    const glm::vec3 expected = glm::normalize(glm::vec3(2.0f * q + q * s, q * s, 0.0f));
    EXPECT_NEAR(glm::distance(glm::vec3(m.vertices[0].tangent), expected), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::degrees(std::atan2(m.vertices[0].tangent.y, m.vertices[0].tangent.x)), 14.64f, 0.01f);
    EXPECT_EQ(m.vertices.size(), 4u) << "one orientation: no split";
}

TEST(Tangents, WeldedAndUnweldedInputGiveTheSameTangentPerCorner) {
    // MikkTSpace identifies vertices by value, so an index buffer with shared vertices and a triangle
    // soup of copies must give bit-identical tangents.
    for (const std::string& name : {std::string("sphere"), std::string("torus"), std::string("cube")}) {
        const Mesh welded = make_builtin(name);
        Mesh soup = unwelded(welded);
        compute_tangents(soup);
        ASSERT_EQ(soup.indices.size(), welded.indices.size());
        for (size_t k = 0; k < welded.indices.size(); ++k)
            ASSERT_EQ(soup.vertices[soup.indices[k]].tangent, welded.vertices[welded.indices[k]].tangent)
                << name << " corner " << k;
    }
}

TEST(Tangents, ZeroUvAreaAndRepeatedVerticesGiveFiniteOrthonormalFrames) {
    Mesh m;
    m.vertices = {vtx({0, 0, 0}, {0, 0}), vtx({1, 0, 0}, {1, 0}), vtx({1, 1, 0}, {1, 1}), vtx({0, 1, 0}, {0.5f, 0.5f}),
                  vtx({0, 2, 0}, {0.5f, 0.5f})};
    // Triangle 2 has zero UV area (all uvs on the diagonal); triangle 3 repeats a vertex.
    m.indices = {0, 1, 2, 0, 2, 3, 3, 2, 4, 2, 2, 4};
    m.has_normals = m.has_uvs = true;
    compute_tangents(m);
    for (const Vertex& v : m.vertices) {
        EXPECT_TRUE(std::isfinite(v.tangent.x) && std::isfinite(v.tangent.y) && std::isfinite(v.tangent.z));
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
        EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
    }
    // The zero-area triangle joins its neighbour's group, so vertex 0 keeps the +X tangent.
    EXPECT_NEAR(glm::distance(glm::vec3(m.vertices[0].tangent), glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
}

TEST(PerTriangleTangents, UnweldsAndGramSchmidtsAgainstTheVertexNormal) {
    const Mesh sphere = make_uv_sphere(1.0f, 16, 8);
    const Mesh pt = with_per_triangle_tangents(sphere);
    ASSERT_EQ(pt.vertices.size(), sphere.indices.size());
    for (size_t k = 0; k < pt.vertices.size(); ++k) {
        const Vertex& v = pt.vertices[k];
        EXPECT_EQ(v.normal, sphere.vertices[sphere.indices[k]].normal);
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
        EXPECT_EQ(v.tangent.w, 1.0f);
    }
    // Within a triangle all three corners share T (before orthogonalisation): on a flat mesh they agree.
    Mesh strip = mirrored_strip(2);
    const Mesh ps = with_per_triangle_tangents(strip);
    for (size_t t = 0; t < ps.vertices.size(); t += 3) {
        const float cx = (ps.vertices[t].position.x + ps.vertices[t + 1].position.x + ps.vertices[t + 2].position.x) / 3.0f;
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(ps.vertices[t + k].tangent.w, cx < 0.0f ? -1.0f : 1.0f);
            EXPECT_NEAR(glm::distance(bitangent(ps.vertices[t + k]), glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
        }
    }
}

TEST(PerTriangleTangents, AgreesWithMikkOnAFlatPlaneButNotOnACurvedMesh) {
    const Mesh plane = make_plane(2.0f, 3);
    const Mesh pt = with_per_triangle_tangents(plane);
    for (size_t k = 0; k < pt.vertices.size(); ++k)
        EXPECT_NEAR(glm::distance(glm::vec3(pt.vertices[k].tangent), glm::vec3(plane.vertices[plane.indices[k]].tangent)),
                    0.0f, 1e-6f);
    // A sheared UV layout on a curved surface: per-triangle tangents differ between a vertex's triangles.
    Mesh torus = make_torus(0.8f, 0.35f, 12, 8);
    for (Vertex& v : torus.vertices) v.uv.x += 0.7f * v.uv.y * v.uv.y;
    compute_tangents(torus);
    const Mesh tt = with_per_triangle_tangents(torus);
    float max_diff = 0.0f;
    for (size_t k = 0; k < tt.vertices.size(); ++k)
        max_diff = std::max(max_diff, glm::distance(glm::vec3(tt.vertices[k].tangent),
                                                    glm::vec3(torus.vertices[torus.indices[k]].tangent)));
    EXPECT_GT(max_diff, 0.01f) << "the two bases are different constructions";
}
