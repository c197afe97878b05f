// SPDX-License-Identifier: MIT
#include "bake/terrain.h"

#include "core/error.h"
#include "mesh/tangents.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace relief::bake {

namespace {

struct Grid {
    const maps::ImageF& img;
    int w, h;
    float sx, sz, sy;  // world units per pixel step (x, z) and per unit height
    float at(int x, int y) const { return img.at(std::clamp(x, 0, w - 1), std::clamp(y, 0, h - 1)); }
    float bilinear(float x, float y) const {
        const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
        const float fx = x - float(x0), fy = y - float(y0);
        return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
    }
    /// Gradient-based unit normal at a (possibly fractional) grid point.
    glm::vec3 normal(float x, float y) const {
        const float e = 1.0f;
        const float dx = (bilinear(std::min(x + e, float(w - 1)), y) - bilinear(std::max(x - e, 0.0f), y)) * sy /
                         ((std::min(x + e, float(w - 1)) - std::max(x - e, 0.0f)) * sx);
        const float dz = (bilinear(x, std::min(y + e, float(h - 1))) - bilinear(x, std::max(y - e, 0.0f))) * sy /
                         ((std::min(y + e, float(h - 1)) - std::max(y - e, 0.0f)) * sz);
        return glm::normalize(glm::vec3(-dx, 1.0f, -dz));
    }
};

struct Rect {
    int x0, y0, w, h;  // cells: grid points x0..x0+w, y0..y0+h
};

}  // namespace

std::vector<ParamSpec> terrain_params() {
    const TerrainSettings d;
    return {
        {.key = "width", .label = "Width", .type = ParamType::Float, .default_value = d.width, .min = 1e-6, .max = 1e9,
         .help = "world size along X"},
        {.key = "height-scale", .label = "Height scale", .type = ParamType::Float, .default_value = d.height_scale, .min = 0,
         .max = 1e9, .help = "world height of white"},
        {.key = "max-error", .label = "Max error", .type = ParamType::Float, .default_value = d.max_error, .min = 0, .max = 1e9,
         .help = "simplify to this vertical error in world units (0: the dense grid)"},
    };
}

void apply_terrain_values(const ParamValues& v, TerrainSettings& s) {
    s.width = v.get_float("width");
    s.height_scale = v.get_float("height-scale");
    s.max_error = v.get_float("max-error");
}

mesh::Mesh terrain_from_height(const maps::ImageF& height, const TerrainSettings& settings, TerrainReport* report) {
    if (height.channels != 1) throw Error("terrain: the height map must have one channel");
    if (height.width < 2 || height.height < 2) throw Error("terrain: the height map must be at least 2x2");
    const int W = height.width, H = height.height;
    const float depth = settings.width * float(H - 1) / float(W - 1);
    const Grid g{height, W, H, settings.width / float(W - 1), depth / float(H - 1), settings.height_scale};
    mesh::Mesh m;
    m.name = "terrain";
    m.has_normals = m.has_uvs = true;
    const auto make_vertex = [&](float x, float y, float h) {
        mesh::Vertex v;
        v.position = glm::vec3((x / float(W - 1) - 0.5f) * settings.width, h * settings.height_scale, (y / float(H - 1) - 0.5f) * depth);
        v.uv = glm::vec2(x / float(W - 1), 1.0f - y / float(H - 1));
        v.normal = g.normal(x, y);
        return v;
    };
    TerrainReport rep;
    rep.dense_triangles = 2 * size_t(W - 1) * size_t(H - 1);

    if (settings.max_error <= 0.0f) {
        m.vertices.reserve(size_t(W) * size_t(H));
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) m.vertices.push_back(make_vertex(float(x), float(y), height.at(x, y)));
        m.indices.reserve(rep.dense_triangles * 3);
        for (int y = 0; y + 1 < H; ++y)
            for (int x = 0; x + 1 < W; ++x) {
                const auto a = std::uint32_t(y * W + x), b = a + 1, c = a + std::uint32_t(W), d = c + 1;
                // Counter-clockwise seen from above (+Y): a(-x,-z) -> c(-x,+z) -> d(+x,+z).
                m.indices.insert(m.indices.end(), {a, c, d, a, d, b});
            }
    } else {
        const float tolerance = settings.max_error / std::max(settings.height_scale, 1e-20f);  // in map units
        std::vector<Rect> leaves{{0, 0, W - 1, H - 1}};
        std::vector<std::uint8_t> corner(size_t(W) * size_t(H), 0);
        // Border points of a rectangle, counter-clockwise seen from above, that are corners of any leaf.
        const auto border = [&](const Rect& r, std::vector<glm::ivec2>& out) {
            out.clear();
            const auto add = [&](int x, int y) {
                if (corner[size_t(y) * size_t(W) + size_t(x)]) out.emplace_back(x, y);
            };
            for (int y = r.y0; y < r.y0 + r.h; ++y) add(r.x0, y);             // west edge, -z -> +z
            for (int x = r.x0; x < r.x0 + r.w; ++x) add(x, r.y0 + r.h);       // south edge, -x -> +x
            for (int y = r.y0 + r.h; y > r.y0; --y) add(r.x0 + r.w, y);       // east edge, +z -> -z
            for (int x = r.x0 + r.w; x > r.x0; --x) add(x, r.y0);             // north edge, +x -> -x
        };
        std::vector<glm::ivec2> ring;
        for (;;) {
            std::fill(corner.begin(), corner.end(), 0);
            for (const Rect& r : leaves)
                for (auto [x, y] : {std::pair{r.x0, r.y0}, {r.x0 + r.w, r.y0}, {r.x0, r.y0 + r.h}, {r.x0 + r.w, r.y0 + r.h}})
                    corner[size_t(y) * size_t(W) + size_t(x)] = 1;
            std::vector<Rect> next;
            bool split_any = false;
            float worst = 0.0f;
            for (const Rect& r : leaves) {
                float err = 0.0f;
                if (r.w > 1 || r.h > 1) {
                    border(r, ring);
                    const glm::vec2 c(float(r.x0) + 0.5f * float(r.w), float(r.y0) + 0.5f * float(r.h));
                    const float hc = g.bilinear(c.x, c.y);
                    for (size_t k = 0; k < ring.size() && err <= tolerance; ++k) {
                        const glm::vec2 a(ring[k]), b(ring[(k + 1) % ring.size()]);
                        const float ha = height.at(ring[k].x, ring[k].y), hb = height.at(ring[(k + 1) % ring.size()].x, ring[(k + 1) % ring.size()].y);
                        const float area2 = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
                        if (area2 == 0.0f) continue;
                        const int x0 = int(std::floor(std::min({a.x, b.x, c.x}))), x1 = int(std::ceil(std::max({a.x, b.x, c.x})));
                        const int y0 = int(std::floor(std::min({a.y, b.y, c.y}))), y1 = int(std::ceil(std::max({a.y, b.y, c.y})));
                        for (int y = y0; y <= y1; ++y)
                            for (int x = x0; x <= x1; ++x) {
                                const glm::vec2 q{float(x), float(y)};
                                const float wa = ((b.x - q.x) * (c.y - q.y) - (c.x - q.x) * (b.y - q.y)) / area2;
                                const float wb = ((c.x - q.x) * (a.y - q.y) - (a.x - q.x) * (c.y - q.y)) / area2;
                                const float wc = 1.0f - wa - wb;
                                if (wa < -1e-6f || wb < -1e-6f || wc < -1e-6f) continue;
                                err = std::max(err, std::abs(wa * ha + wb * hb + wc * hc - height.at(x, y)));
                            }
                    }
                }
                if (err > tolerance) {
                    split_any = true;
                    const int w1 = std::max(1, r.w / 2), h1 = std::max(1, r.h / 2);
                    if (r.w > 1 && r.h > 1) {
                        next.push_back({r.x0, r.y0, w1, h1});
                        next.push_back({r.x0 + w1, r.y0, r.w - w1, h1});
                        next.push_back({r.x0, r.y0 + h1, w1, r.h - h1});
                        next.push_back({r.x0 + w1, r.y0 + h1, r.w - w1, r.h - h1});
                    } else if (r.w > 1) {
                        next.push_back({r.x0, r.y0, w1, r.h});
                        next.push_back({r.x0 + w1, r.y0, r.w - w1, r.h});
                    } else {
                        next.push_back({r.x0, r.y0, r.w, h1});
                        next.push_back({r.x0, r.y0 + h1, r.w, r.h - h1});
                    }
                } else {
                    next.push_back(r);
                    worst = std::max(worst, err);
                }
            }
            leaves = std::move(next);
            rep.max_error = worst * settings.height_scale;
            if (!split_any) break;
        }
        // Emit: shared grid vertices, one centre vertex per leaf.
        std::unordered_map<std::uint32_t, std::uint32_t> grid_vertex;
        const auto vertex_at = [&](glm::ivec2 p) {
            const auto key = std::uint32_t(p.y * W + p.x);
            auto [it, inserted] = grid_vertex.try_emplace(key, std::uint32_t(m.vertices.size()));
            if (inserted) m.vertices.push_back(make_vertex(float(p.x), float(p.y), height.at(p.x, p.y)));
            return it->second;
        };
        for (const Rect& r : leaves) {
            border(r, ring);
            if (r.w == 1 && r.h == 1) {  // one cell: two triangles, no centre vertex (the error check skips it too)
                const std::uint32_t a = vertex_at(ring[0]), b = vertex_at(ring[1]), c = vertex_at(ring[2]), d = vertex_at(ring[3]);
                m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
                continue;
            }
            const float cx = float(r.x0) + 0.5f * float(r.w), cy = float(r.y0) + 0.5f * float(r.h);
            const auto center = std::uint32_t(m.vertices.size());
            m.vertices.push_back(make_vertex(cx, cy, g.bilinear(cx, cy)));
            for (size_t k = 0; k < ring.size(); ++k)
                m.indices.insert(m.indices.end(), {center, vertex_at(ring[k]), vertex_at(ring[(k + 1) % ring.size()])});
        }
    }
    rep.triangles = m.triangle_count();
    mesh::compute_tangents(m);
    if (report) *report = rep;
    return m;
}

}  // namespace relief::bake
