// SPDX-License-Identifier: MIT
#include "bake/uv_layout.h"

#include "core/intended_wrap.h"

#include <tbb/parallel_for.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <unordered_map>

namespace relief::bake {

namespace {

/// For each triangle its weight in the overlap count: 0 if a later triangle has the same three UV corners
/// in the same order (it owns no texel then: the later copy has the same distance to every texel and wins the
/// tie), else the number of its copies, itself included, capped at 2 (the count needs no more).
std::vector<std::uint8_t> copy_weights(const std::vector<UvTriangle>& tris) {
    using Key = std::array<std::uint32_t, 6>;
    struct KeyHash {
        RELIEF_INTENDED_WRAP size_t operator()(const Key& k) const {  // FNV-1a
            size_t h = 1469598103934665603ull;
            for (std::uint32_t v : k) h = (h ^ v) * 1099511628211ull;
            return h;
        }
    };
    const auto key = [](const UvTriangle& t) {
        // Corners in order (not sorted): then every distance the copies give is bit-identical.
        const glm::vec2* p = t.p;
        Key k;
        for (size_t i = 0; i < 3; ++i) {
            // +0.0f folds -0.0 into 0.0, so equal coordinates give equal bits.
            const float x = p[i].x + 0.0f, y = p[i].y + 0.0f;
            std::memcpy(&k[2 * i], &x, 4);
            std::memcpy(&k[2 * i + 1], &y, 4);
        }
        return k;
    };
    struct Copies {
        std::uint32_t kept;  ///< the last copy
        std::uint8_t count;
    };
    std::vector<std::uint8_t> weight(tris.size(), 0);
    std::unordered_map<Key, Copies, KeyHash> seen;  // scanning from the end: the first seen is the last copy
    seen.reserve(tris.size());
    for (size_t f = tris.size(); f > 0;) {  // --f first: f never wraps below 0 (unsigned-integer-overflow)
        --f;
        if (tris[f].area2 == 0.0f) continue;
        const auto [it, first] = seen.try_emplace(key(tris[f]), Copies{std::uint32_t(f), 0});
        it->second.count = std::uint8_t(std::min(2, it->second.count + 1));
        weight[it->second.kept] = it->second.count;
    }
    return weight;
}

/// The texel columns of the row whose centres lie at height `cy` that can be within `reach` of triangle t,
/// conservatively: the nearest point of t to such a centre lies in the slab |y - cy| <= reach, so the centre's
/// x is within reach of the x-extent of t's part in that slab. False if t does not meet the slab.
bool row_span(const UvTriangle& t, float cy, float reach, int* x0, int* x1) {
    const float lo = cy - reach, hi = cy + reach;
    float min_x = std::numeric_limits<float>::max(), max_x = -std::numeric_limits<float>::max();
    const auto add = [&](float x) {
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
    };
    for (int e = 0; e < 3; ++e) {
        const glm::vec2 a = t.p[e], b = t.p[(e + 1) % 3];
        if (a.y >= lo && a.y <= hi) add(a.x);
        for (const float line : {lo, hi})
            if ((a.y - line) * (b.y - line) < 0.0f) add(a.x + (b.x - a.x) * (line - a.y) / (b.y - a.y));
    }
    if (min_x > max_x) return false;
    // Texel x has its centre at x + 0.5; one texel more on each side absorbs rounding.
    *x0 = int(std::floor(std::max(min_x - reach - 0.5f, -2.0f))) - 1;
    *x1 = int(std::ceil(std::min(max_x + reach - 0.5f, 1e9f))) + 1;
    return true;
}

}  // namespace

TexelOwners rasterise_uv_layout(const std::vector<UvTriangle>& tris, int width, int height) {
    TexelOwners out;
    const size_t n = size_t(width) * size_t(height);
    out.triangle.assign(n, -1);
    std::vector<float> distance(n, std::numeric_limits<float>::max());
    std::vector<std::uint8_t> inside_count(n, 0);  // 0, 1, or 2 = "two or more"
    constexpr float kReach = 0.70710678f;  // half a texel diagonal
    constexpr float kInsideEps = 1e-4f;    // strictly inside: shared edges do not count as overlap
    struct TexelRect {
        int x0, x1, y0, y1;
    };
    const std::vector<std::uint8_t> weight = copy_weights(tris);
    double area_texels = 0.0;
    std::vector<TexelRect> rects(tris.size());
    // Bands of rows in parallel; each band visits its triangles last to first, and the first to reach a
    // texel at the smallest distance owns it (= the last triangle wins ties, in file order).
    constexpr int kBandRows = 16, kTileColumns = 16;
    const int bands = (height + kBandRows - 1) / kBandRows;
    std::vector<std::vector<std::uint32_t>> band_triangles(static_cast<size_t>(bands));
    for (size_t f = 0; f < tris.size(); ++f) {
        const UvTriangle& t = tris[f];
        if (t.area2 == 0.0f) continue;
        area_texels += 0.5 * std::abs(double(t.area2));
        if (weight[f] == 0) {
            ++out.duplicate_triangles;
            continue;
        }
        const glm::vec2 lo = glm::min(t.p[0], glm::min(t.p[1], t.p[2])) - kReach;
        const glm::vec2 hi = glm::max(t.p[0], glm::max(t.p[1], t.p[2])) + kReach;
        TexelRect& r = rects[f];
        r.x0 = std::max(0, int(std::floor(std::max(lo.x - 0.5f, -1.0f))));
        r.x1 = std::min(width - 1, int(std::ceil(std::min(hi.x - 0.5f, float(width)))));
        r.y0 = std::max(0, int(std::floor(std::max(lo.y - 0.5f, -1.0f))));
        r.y1 = std::min(height - 1, int(std::ceil(std::min(hi.y - 0.5f, float(height)))));
        if (r.x0 > r.x1 || r.y0 > r.y1) continue;
        for (int b = r.y0 / kBandRows; b <= r.y1 / kBandRows; ++b) band_triangles[size_t(b)].push_back(std::uint32_t(f));
    }
    std::atomic<size_t> covered{0}, overlapping{0}, visits{0};
    const int tile_count = (width + kTileColumns - 1) / kTileColumns;
    tbb::parallel_for(0, bands, [&](int band) {
        const int band_y0 = band * kBandRows, band_y1 = std::min(height, band_y0 + kBandRows) - 1;
        const int band_rows = band_y1 - band_y0 + 1;
        // Texels of each tile that are not final yet; a final texel is inside a triangle (distance 0: no
        // earlier triangle can be nearer) and already counted as overlapping.
        std::vector<int> open(static_cast<size_t>(tile_count));
        for (int tx = 0; tx < tile_count; ++tx) open[static_cast<size_t>(tx)] = std::min(kTileColumns, width - tx * kTileColumns) * band_rows;
        int band_open = width * band_rows;
        size_t band_visits = 0;
        const std::vector<std::uint32_t>& list = band_triangles[size_t(band)];
        for (size_t k = list.size(); k > 0 && band_open > 0;) {  // --k first: k never wraps below 0
            --k;
            const std::uint32_t f = list[k];
            const UvTriangle& t = tris[f];
            const TexelRect& r = rects[f];
            const int inside_weight = weight[f];
            for (int y = std::max(r.y0, band_y0); y <= std::min(r.y1, band_y1); ++y) {
                // Only the texels of this row within reach of the triangle, not its whole bounding box: for
                // a stack of large triangles the box's empty corner would be visited once per triangle.
                int sx0 = 0, sx1 = -1;
                if (!row_span(t, float(y) + 0.5f, kReach, &sx0, &sx1)) continue;
                sx0 = std::max(sx0, r.x0);
                sx1 = std::min(sx1, r.x1);
                for (int tx = sx0 / kTileColumns; sx0 <= sx1 && tx <= sx1 / kTileColumns; ++tx) {
                    if (open[static_cast<size_t>(tx)] == 0) continue;
                    const int x0 = std::max(sx0, tx * kTileColumns), x1 = std::min(sx1, tx * kTileColumns + kTileColumns - 1);
                    for (int x = x0; x <= x1; ++x) {
                        const size_t i = size_t(y) * size_t(width) + size_t(x);
                        if (inside_count[i] >= 2 && distance[i] == 0.0f) continue;  // final
                        ++band_visits;
                        const glm::vec2 c(float(x) + 0.5f, float(y) + 0.5f);
                        float d = 0.0f;
                        clamped_barycentric(t, c, &d);
                        if (d > kReach) continue;
                        const glm::vec3 w = barycentric(t, c);
                        if (std::min({w.x, w.y, w.z}) > kInsideEps)
                            inside_count[i] = std::uint8_t(std::min(2, inside_count[i] + inside_weight));
                        if (d < distance[i]) {
                            distance[i] = d;
                            out.triangle[i] = std::int32_t(f);
                        }
                        if (inside_count[i] >= 2 && distance[i] == 0.0f) {
                            --open[static_cast<size_t>(tx)];
                            --band_open;
                        }
                    }
                }
            }
        }
        size_t band_covered = 0, band_overlapping = 0;
        for (size_t i = size_t(band_y0) * size_t(width); i < size_t(band_y1 + 1) * size_t(width); ++i) {
            band_covered += out.triangle[i] >= 0;
            band_overlapping += inside_count[i] >= 2;
        }
        covered += band_covered;
        overlapping += band_overlapping;
        visits += band_visits;
    });
    out.covered = covered.load();
    out.overlapping = overlapping.load();
    out.texel_visits = visits.load();
    out.layers = out.covered ? area_texels / double(out.covered) : 0.0;
    return out;
}

std::string uv_overlap_warning(const TexelOwners& owners) {
    char share[32], layers[32];
    std::snprintf(share, sizeof share, "%.1f%%", owners.covered ? 100.0 * double(owners.overlapping) / double(owners.covered) : 0.0);
    std::snprintf(layers, sizeof layers, "%.0f", owners.layers);
    std::string w = std::to_string(owners.overlapping) + " texels (" + share +
                    " of the UV layout) lie in two or more UV triangles: overlapping UV islands, the last triangle wins "
                    "(the seed's dice example)";
    if (owners.layers > kHeavyUvLayers)
        w += "; heavy overlap: the UV triangles cover the layout " + std::string(layers) + " times over (" +
             std::to_string(owners.duplicate_triangles) + " exact duplicates skipped)";
    return w;
}

}  // namespace relief::bake
