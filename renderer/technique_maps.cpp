// SPDX-License-Identifier: MIT
#include "renderer/technique_maps.h"

#include "maps/height_generators.h"
#include "maps/normal_encoding.h"
#include "maps/normal_maps.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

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
    const int tw = tangent_normals.width, th = tangent_normals.height;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const mesh::Vertex* v[3] = {&mesh.vertices[mesh.indices[t]], &mesh.vertices[mesh.indices[t + 1]],
                                    &mesh.vertices[mesh.indices[t + 2]]};
        glm::vec2 p[3];  // texel coordinates, y down (row 0 = top = v at its maximum)
        for (int i = 0; i < 3; ++i)
            p[i] = {v[i]->uv.x / uv_tiles.x * float(w), (1.0f - v[i]->uv.y / uv_tiles.y) * float(h)};
        const float area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
        if (std::abs(area) < 1e-12f) continue;
        const int x0 = std::max(0, int(std::floor(std::min({p[0].x, p[1].x, p[2].x}))));
        const int x1 = std::min(w - 1, int(std::ceil(std::max({p[0].x, p[1].x, p[2].x}))));
        const int y0 = std::max(0, int(std::floor(std::min({p[0].y, p[1].y, p[2].y}))));
        const int y1 = std::min(h - 1, int(std::ceil(std::max({p[0].y, p[1].y, p[2].y}))));
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                const glm::vec2 c(float(x) + 0.5f, float(y) + 0.5f);
                auto edge = [&](glm::vec2 a, glm::vec2 b) { return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y); };
                const float b0 = edge(p[1], p[2]) / area, b1 = edge(p[2], p[0]) / area, b2 = edge(p[0], p[1]) / area;
                const float eps = -1e-4f;
                if (b0 < eps || b1 < eps || b2 < eps) continue;
                const glm::vec3 n = glm::normalize(b0 * v[0]->normal + b1 * v[1]->normal + b2 * v[2]->normal);
                glm::vec3 tan = b0 * glm::vec3(v[0]->tangent) + b1 * glm::vec3(v[1]->tangent) + b2 * glm::vec3(v[2]->tangent);
                tan = glm::normalize(tan - n * glm::dot(n, tan));
                const float sign = v[0]->tangent.w < 0.0f ? -1.0f : 1.0f;
                const glm::vec3 bit = sign * glm::cross(n, tan);
                // The tangent-space texel under this uv (nearest; the tile repeats).
                const glm::vec2 uv = b0 * v[0]->uv + b1 * v[1]->uv + b2 * v[2]->uv;
                const float fu = uv.x - std::floor(uv.x), fv = uv.y - std::floor(uv.y);
                const int tx = std::clamp(int(fu * float(tw)), 0, tw - 1);
                const int ty = std::clamp(int((1.0f - fv) * float(th)), 0, th - 1);
                const glm::vec3 nt = decode(tangent_normals, tx, ty);
                const glm::vec3 no = glm::normalize(nt.x * tan + nt.y * bit + nt.z * n);
                for (int k = 0; k < 3; ++k) out.at(x, y, k) = maps::encode_normal_component(no[k]);
            }
        }
    }
    return out;
}

}  // namespace relief::renderer
