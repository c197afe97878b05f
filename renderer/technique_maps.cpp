// SPDX-License-Identifier: MIT
#include "renderer/technique_maps.h"

#include "bake/uv_layout.h"
#include "maps/height_generators.h"
#include "maps/normal_encoding.h"
#include "maps/normal_maps.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace relief::renderer {

namespace {

glm::vec3 decode(const maps::Image8& img, int x, int y) {
    return {maps::decode_normal_component(img.at(x, y, 0)), maps::decode_normal_component(img.at(x, y, 1)),
            maps::decode_normal_component(img.at(x, y, 2))};
}

}  // namespace

maps::ImageF make_brick_heights(int size) {
    maps::BrickOptions o;
    o.width = o.height = size;
    o.rows = 4;          // even: tileable
    o.columns = 2;
    o.mortar = 0.14;     // of the brick height
    o.mortar_depth = 0.8;
    o.bevel = 0.2;
    o.variation = 0.12;
    o.seed = 7;
    return maps::bricks(o);
}

maps::Image8 tangent_normals_from_heights(const maps::ImageF& heights, float strength) {
    maps::NormalOptions o;
    o.method = maps::NormalMethod::Gradient;  // H = right - left over two texels: dh/du = H * width / 2
    o.strength = strength * float(heights.width) * 0.5f;
    o.edge = maps::Edge::Wrap;
    o.green = maps::GreenAxis::OpenGL;
    return maps::height_to_normal_map8(heights, o);
}

maps::Image8 bake_object_normals(const mesh::Mesh& mesh, const maps::Image8& tangent_normals, glm::vec2 uv_tiles) {
    const int w = std::min(2048, int(std::lround(float(tangent_normals.width) * uv_tiles.x)));
    const int h = std::min(2048, int(std::lround(float(tangent_normals.height) * uv_tiles.y)));
    maps::Image8 out(w, h, 4, 255);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) out.at(x, y, 0) = out.at(x, y, 1) = 128;  // uncovered: +Z, still valid
    // The UV layout as texels through the bakers' one rasteriser (bake/uv_layout.h): the same texel ownership,
    // overlap rule and conservative edges as `relief bake normals`, so the two object-space maps agree.
    std::vector<bake::UvTriangle> tris;
    tris.reserve(mesh.indices.size() / 3);
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        bake::UvTriangle tri{};
        for (int i = 0; i < 3; ++i) {
            const glm::vec2 uv = mesh.vertices[mesh.indices[t + size_t(i)]].uv;
            tri.p[i] = {uv.x / uv_tiles.x * float(w), (1.0f - uv.y / uv_tiles.y) * float(h)};  // y down: row 0 = top
        }
        tri.area2 = (tri.p[1].x - tri.p[0].x) * (tri.p[2].y - tri.p[0].y) - (tri.p[2].x - tri.p[0].x) * (tri.p[1].y - tri.p[0].y);
        if (std::abs(tri.area2) < 1e-12f) tri.area2 = 0.0f;
        tris.push_back(tri);
    }
    const bake::TexelOwners owners = bake::rasterise_uv_layout(tris, w, h);
    const int tw = tangent_normals.width, th = tangent_normals.height;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::int32_t owner = owners.triangle[size_t(y) * size_t(w) + size_t(x)];
            if (owner < 0) continue;
            const size_t t = size_t(owner) * 3;
            const mesh::Vertex* v[3] = {&mesh.vertices[mesh.indices[t]], &mesh.vertices[mesh.indices[t + 1]],
                                        &mesh.vertices[mesh.indices[t + 2]]};
            const glm::vec3 b = bake::clamped_barycentric(tris[size_t(owner)], {float(x) + 0.5f, float(y) + 0.5f}, nullptr);
            const glm::vec3 n = glm::normalize(b[0] * v[0]->normal + b[1] * v[1]->normal + b[2] * v[2]->normal);
            glm::vec3 tan = b[0] * glm::vec3(v[0]->tangent) + b[1] * glm::vec3(v[1]->tangent) + b[2] * glm::vec3(v[2]->tangent);
            tan = glm::normalize(tan - n * glm::dot(n, tan));
            const float sign = v[0]->tangent.w < 0.0f ? -1.0f : 1.0f;
            const glm::vec3 bit = sign * glm::cross(n, tan);
            // The tangent-space texel under this uv (nearest; the tile repeats).
            const glm::vec2 uv = b[0] * v[0]->uv + b[1] * v[1]->uv + b[2] * v[2]->uv;
            const float fu = uv.x - std::floor(uv.x), fv = uv.y - std::floor(uv.y);
            const int tx = std::clamp(int(fu * float(tw)), 0, tw - 1);
            const int ty = std::clamp(int((1.0f - fv) * float(th)), 0, th - 1);
            const glm::vec3 nt = decode(tangent_normals, tx, ty);
            const glm::vec3 no = glm::normalize(nt.x * tan + nt.y * bit + nt.z * n);
            for (int k = 0; k < 3; ++k) out.at(x, y, k) = maps::encode_normal_component(no[k]);
        }
    }
    return out;
}

}  // namespace relief::renderer
