// SPDX-License-Identifier: MIT
#include "mesh/primitives.h"

#include "core/error.h"
#include "mesh/tangents.h"

#include <cmath>
#include <functional>
#include <numbers>

namespace relief::mesh {

namespace {

struct SurfacePoint {
    glm::vec3 position;
    glm::vec3 normal;
};

/// Grid of (nu+1)*(nv+1) vertices over the parameter square; f maps (u,v) in [0,1]² to a point and normal.
/// Triangles are wound so that dP/du × dP/dv faces the front.
Mesh parametric_grid(int nu, int nv, glm::vec2 uv_scale, const std::function<SurfacePoint(float, float)>& f) {
    Mesh m;
    m.vertices.reserve(size_t(nu + 1) * size_t(nv + 1));
    for (int j = 0; j <= nv; ++j) {
        for (int i = 0; i <= nu; ++i) {
            const float u = float(i) / float(nu), v = float(j) / float(nv);
            const SurfacePoint p = f(u, v);
            Vertex vert;
            vert.position = p.position;
            vert.normal = glm::normalize(p.normal);
            vert.uv = glm::vec2(u, v) * uv_scale;
            m.vertices.push_back(vert);
        }
    }
    const auto at = [nu](int i, int j) { return std::uint32_t(j * (nu + 1) + i); };
    // Zero-area triangles (a sphere's pole caps) are dropped: they carry no surface and would only
    // confuse tangent generation.
    const auto add = [&m](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const glm::vec3 n = glm::cross(m.vertices[b].position - m.vertices[a].position,
                                       m.vertices[c].position - m.vertices[a].position);
        if (glm::dot(n, n) > 1e-14f) m.indices.insert(m.indices.end(), {a, b, c});
    };
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            add(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            add(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
    m.has_normals = m.has_uvs = true;
    return m;
}

void append(Mesh& dst, const Mesh& src) {
    const auto base = std::uint32_t(dst.vertices.size());
    dst.vertices.insert(dst.vertices.end(), src.vertices.begin(), src.vertices.end());
    for (std::uint32_t i : src.indices) dst.indices.push_back(base + i);
}

Mesh flat_face(glm::vec3 center, glm::vec3 u_axis, glm::vec3 v_axis, float size, int subdivisions, glm::vec2 uv_scale) {
    const glm::vec3 n = glm::normalize(glm::cross(u_axis, v_axis));
    return parametric_grid(subdivisions, subdivisions, uv_scale, [&](float u, float v) {
        return SurfacePoint{center + size * ((u - 0.5f) * u_axis + (v - 0.5f) * v_axis), n};
    });
}

constexpr float kTau = 2.0f * std::numbers::pi_v<float>;

}  // namespace

Mesh make_plane(float size, int subdivisions, glm::vec2 uv_scale) {
    Mesh m = flat_face(glm::vec3(0.0f), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), size, subdivisions, uv_scale);
    m.name = "plane";
    compute_tangents(m);
    return m;
}

Mesh make_uv_sphere(float radius, int segments, int rings, glm::vec2 uv_scale) {
    Mesh m = parametric_grid(segments, rings, uv_scale, [radius](float u, float v) {
        const float phi = kTau * u;
        const float theta = std::numbers::pi_v<float> * (1.0f - v);  // from the north pole
        const glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
        return SurfacePoint{radius * n, n};
    });
    m.name = "sphere";
    compute_tangents(m);
    return m;
}

Mesh make_cube(float size, int subdivisions, glm::vec2 uv_scale) {
    Mesh m;
    const float h = 0.5f * size;
    const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    append(m, flat_face(h * z, x, y, size, subdivisions, uv_scale));    // +Z
    append(m, flat_face(h * x, -z, y, size, subdivisions, uv_scale));   // +X
    append(m, flat_face(-h * z, -x, y, size, subdivisions, uv_scale));  // -Z
    append(m, flat_face(-h * x, z, y, size, subdivisions, uv_scale));   // -X
    append(m, flat_face(h * y, x, -z, size, subdivisions, uv_scale));   // +Y
    append(m, flat_face(-h * y, x, z, size, subdivisions, uv_scale));   // -Y
    m.name = "cube";
    m.has_normals = m.has_uvs = true;
    compute_tangents(m);
    return m;
}

Mesh make_torus(float major_radius, float minor_radius, int segments, int sides, glm::vec2 uv_scale) {
    Mesh m = parametric_grid(segments, sides, uv_scale, [=](float u, float v) {
        const float phi = kTau * u, psi = kTau * v;
        const glm::vec3 ring(std::sin(phi), 0.0f, std::cos(phi));
        const glm::vec3 n = std::cos(psi) * ring + std::sin(psi) * glm::vec3(0, 1, 0);
        return SurfacePoint{major_radius * ring + minor_radius * n, n};
    });
    m.name = "torus";
    compute_tangents(m);
    return m;
}

Mesh make_builtin(std::string_view name, int density) {
    density = std::max(density, 1);
    if (name == "plane") return make_plane(2.0f, 16 * density, glm::vec2(2.0f));
    if (name == "sphere") return make_uv_sphere(1.0f, 64 * density, 32 * density, glm::vec2(4.0f, 2.0f));
    if (name == "cube") return make_cube(1.4f, 8 * density, glm::vec2(1.0f));
    if (name == "torus") return make_torus(0.75f, 0.35f, 96 * density, 48 * density, glm::vec2(6.0f, 2.0f));
    throw Error("unknown mesh '" + std::string(name) + "' (valid: plane, sphere, cube, torus)");
}

std::vector<std::string> builtin_mesh_names() { return {"plane", "sphere", "cube", "torus"}; }

}  // namespace relief::mesh
