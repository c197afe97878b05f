// SPDX-License-Identifier: MIT
#include "bake/map_baker.h"

#include "bake/ray_scene.h"
#include "bake/uv_layout.h"
#include "core/error.h"
#include "core/intended_wrap.h"
#include "mesh/tangents.h"

#include <glm/gtc/constants.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <unordered_map>

namespace relief::bake {

namespace {

using Clock = std::chrono::steady_clock;

/// For each UV triangle and corner k, the triangle across the UV edge facing corner k (corners k+1, k+2),
/// or -1: the edge is an island border (or shared by more than two triangles). Zero-area triangles have none.
std::vector<std::array<std::int32_t, 3>> uv_edge_neighbours(const std::vector<UvTriangle>& tris) {
    const auto key = [](glm::vec2 a, glm::vec2 b) {
        if (b.x < a.x || (b.x == a.x && b.y < a.y)) std::swap(a, b);
        return std::array<float, 4>{a.x, a.y, b.x, b.y};
    };
    std::map<std::array<float, 4>, std::vector<std::pair<std::int32_t, int>>> edges;
    for (size_t f = 0; f < tris.size(); ++f) {
        if (tris[f].area2 == 0.0f) continue;
        for (int k = 0; k < 3; ++k) edges[key(tris[f].p[(k + 1) % 3], tris[f].p[(k + 2) % 3])].push_back({std::int32_t(f), k});
    }
    std::vector<std::array<std::int32_t, 3>> out(tris.size(), {-1, -1, -1});
    for (const auto& [edge, sides] : edges)
        if (sides.size() == 2) {
            out[size_t(sides[0].first)][size_t(sides[0].second)] = sides[1].first;
            out[size_t(sides[1].first)][size_t(sides[1].second)] = sides[0].first;
        }
    return out;
}

/// Low-poly edges whose two triangles have different normals at a shared position (split normals).
size_t count_hard_edges(const mesh::Mesh& m) {
    const auto less = [](glm::vec3 a, glm::vec3 b) {
        return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    };
    struct Side {
        glm::vec3 na, nb;
    };
    std::map<std::pair<std::array<float, 3>, std::array<float, 3>>, std::vector<Side>> edges;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e) {
            const mesh::Vertex& va = m.vertices[m.indices[t + size_t(e)]];
            const mesh::Vertex& vb = m.vertices[m.indices[t + size_t((e + 1) % 3)]];
            const bool swap = less(vb.position, va.position);
            const glm::vec3 pa = swap ? vb.position : va.position, pb = swap ? va.position : vb.position;
            edges[{{pa.x, pa.y, pa.z}, {pb.x, pb.y, pb.z}}].push_back({swap ? vb.normal : va.normal, swap ? va.normal : vb.normal});
        }
    size_t hard = 0;
    constexpr float kCos = 0.9998f;  // about 1 degree
    for (const auto& [key, sides] : edges) {
        bool split = false;
        for (size_t i = 1; i < sides.size() && !split; ++i)
            split = glm::dot(sides[0].na, sides[i].na) < kCos || glm::dot(sides[0].nb, sides[i].nb) < kCos;
        hard += split;
    }
    return hard;
}

float bounds_diagonal(const mesh::Mesh& m) { return glm::length(mesh::compute_bounds(m).extent()); }

/// Small deterministic hash -> [0,1) for AO directions.
RELIEF_INTENDED_WRAP float hash01(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return float(x >> 8) * (1.0f / 16777216.0f);
}

/// The AO direction seed of texel `i`, sample `k`, ray `r`: a 32-bit product that wraps on purpose.
RELIEF_INTENDED_WRAP std::uint32_t ao_seed(size_t i, size_t k, int r) {
    return std::uint32_t(i * 977u + std::uint32_t(k * 131 + size_t(r)) * 7919u);
}

glm::vec3 cosine_direction(glm::vec3 n, float r1, float r2) {
    const glm::vec3 a = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 t = glm::normalize(glm::cross(a, n)), b = glm::cross(n, t);
    const float phi = glm::two_pi<float>() * r1, r = std::sqrt(r2);
    return glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0f, 1.0f - r2)) * n);
}

}  // namespace

glm::vec3 to_tangent_space(glm::vec3 n, glm::vec3 N, glm::vec3 T, float w) {
    // Solve n = x*T + y*B + z*N, B = w*C with C = N x T, by Cramer's rule: det = T.(B x N) = w|C|^2 and
    // (x, y, z) = (n.(B x N), n.(N x T), n.(T x B))/det = (n.(C x N), w n.C, n.(T x C))/|C|^2 (w = +-1).
    // Only the direction is kept, so the positive 1/|C|^2 is dropped: two cross products per call.
    const glm::vec3 C = glm::cross(N, T);
    const float c2 = glm::dot(C, C);
    if (!(c2 > 1e-20f)) return glm::vec3(0, 0, 1);
    const glm::vec3 t(glm::dot(n, glm::cross(C, N)), w * glm::dot(n, C), glm::dot(n, glm::cross(T, C)));
    const float len = glm::length(t);
    return len > 0.0f ? t / len : glm::vec3(0, 0, 1);
}

glm::vec3 from_tangent_space(glm::vec3 t, glm::vec3 N, glm::vec3 T, float w) {
    const glm::vec3 B = w * glm::cross(N, T);
    return glm::normalize(t.x * T + t.y * B + t.z * N);
}

void dilate(maps::ImageF& image, maps::Image8& valid, int iterations) {
    const int w = image.width, h = image.height, c = image.channels;
    // Every gutter texel takes the value of the nearest valid texel (its source), copied: a mean of neighbours
    // blurs along the border, and where the fronts of two islands meet it writes a line of a third value (the
    // mean of both islands) into the gutter, the "ghost line" a mipmapped sample then shows.
    // 1. Which texels are filled: rings of 8-neighbours, `iterations` deep (each ring only touches the texels
    //    next to the previous one, so the cost follows the gutter, not the image); each ring texel starts with
    //    the nearest of its filled neighbours' sources.
    // 2. The sources are then relaxed over the filled texels (forward and backward sweeps, each texel taking a
    //    neighbour's source when it is nearer) until nothing changes: ring order alone is chessboard order, and
    //    can hand a texel a source that is not its Euclidean nearest.
    std::vector<std::int32_t> source(size_t(w) * size_t(h), -1);
    for (int i = 0; i < w * h; ++i)
        if (valid.pixels[size_t(i)]) source[size_t(i)] = i;
    const auto distance2 = [w](int x, int y, std::int32_t src) {
        const long long dx = src % w - x, dy = src / w - y;
        return dx * dx + dy * dy;
    };
    // The nearest source among (x, y)'s own and its 8-neighbours'; ties go to the lower texel index, so the
    // result does not depend on the visiting order.
    const auto best_source = [&](int x, int y) {
        std::int32_t best = source[size_t(y) * size_t(w) + size_t(x)];
        long long best_d = best >= 0 ? distance2(x, y, best) : -1;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                const std::int32_t src = source[size_t(ny) * size_t(w) + size_t(nx)];
                if (src < 0) continue;
                const long long d = distance2(x, y, src);
                if (best_d < 0 || d < best_d || (d == best_d && src < best)) best = src, best_d = d;
            }
        return best;
    };
    std::vector<std::pair<int, int>> ring, next_ring, filled;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (!valid.at(x, y)) {
                bool next_to_valid = false;
                for (int dy = -1; dy <= 1 && !next_to_valid; ++dy)
                    for (int dx = -1; dx <= 1 && !next_to_valid; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        next_to_valid = nx >= 0 && ny >= 0 && nx < w && ny < h && valid.at(nx, ny);
                    }
                if (next_to_valid) ring.emplace_back(x, y);
            }
    std::vector<std::int32_t> chosen;
    for (int it = 0; it < iterations && !ring.empty(); ++it) {
        chosen.resize(ring.size());
        for (size_t r = 0; r < ring.size(); ++r) chosen[r] = best_source(ring[r].first, ring[r].second);
        for (size_t r = 0; r < ring.size(); ++r) {
            const auto [x, y] = ring[r];
            source[size_t(y) * size_t(w) + size_t(x)] = chosen[r];
            valid.at(x, y) = 255;
        }
        filled.insert(filled.end(), ring.begin(), ring.end());
        next_ring.clear();
        for (const auto& [x, y] : ring)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h || valid.at(nx, ny)) continue;
                    valid.at(nx, ny) = 1;  // queued
                    next_ring.emplace_back(nx, ny);
                }
        for (const auto& [x, y] : next_ring) valid.at(x, y) = 0;
        ring.swap(next_ring);
    }
    for (bool changed = true; changed;) {
        changed = false;
        for (int pass = 0; pass < 2; ++pass)
            for (size_t k = 0; k < filled.size(); ++k) {
                const auto [x, y] = filled[pass == 0 ? k : filled.size() - 1 - k];
                const std::int32_t best = best_source(x, y);
                std::int32_t& current = source[size_t(y) * size_t(w) + size_t(x)];
                if (best != current) current = best, changed = true;
            }
    }
    for (const auto& [x, y] : filled) {
        const size_t src = size_t(source[size_t(y) * size_t(w) + size_t(x)]);
        for (int k = 0; k < c; ++k)
            image.pixels[(size_t(y) * size_t(w) + size_t(x)) * size_t(c) + size_t(k)] =
                image.pixels[src * size_t(c) + size_t(k)];
    }
}

std::string MapBakeReport::summary() const {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(2);
    s << "bake: " << width << "x" << height << ", " << texels_covered << " texels in the UV layout, " << texels_missed
      << " missed (" << 100.0 * missed_share << "% of the UV area)\n";
    s.precision(3);
    s << "bake: BVH build " << bvh_build_seconds << " s, bake " << bake_seconds << " s, " << rays << " rays, ";
    s.precision(2);
    s << rays_per_second() / 1e6 << " Mrays/s; front " << front_distance << ", back " << back_distance << "\n";
    s.precision(3);
    s << "bake: time in the UV layout " << layout_seconds << " s, rays " << trace_seconds << " s, dilation " << dilate_seconds << " s";
    for (const std::string& w : warnings) s << "\nwarning: " << w;
    return s.str();
}

namespace {

const char* const kSampleChoices[] = {"1", "4", "16"};

double sample_index(int samples) {
    for (int i = 0; i < 3; ++i)
        if (std::to_string(samples) == kSampleChoices[i]) return double(i);
    return -1.0;  // refused by check_value
}

}  // namespace

std::vector<ParamSpec> map_bake_params() {
    const MapBakeSettings d;  // the defaults are MapBakeSettings' own
    return {
        {.key = "size", .label = "Map size", .type = ParamType::Int, .default_value = double(d.width), .min = 16, .max = 8192, .step = 16,
         .help = "map side in texels (the CLI also takes WxH)"},
        {.key = "samples", .label = "Samples", .type = ParamType::Choice, .default_value = sample_index(d.samples_per_texel),
         .choices = {"1", "4", "16"},
         .help = "rays per texel (a 1x1, 2x2 or 4x4 grid inside the texel)"},
        {.key = "front", .label = "Front", .type = ParamType::Float, .default_value = d.front_distance, .min = 0, .max = 1e9,
         .help = "ray reach outside the low-poly (0: 5% of its bounds' diagonal)"},
        {.key = "back", .label = "Back", .type = ParamType::Float, .default_value = d.back_distance, .min = 0, .max = 1e9,
         .help = "ray reach inside the low-poly (0: the front distance)"},
        {.key = "space", .label = "Space", .type = ParamType::Choice, .default_value = 0, .choices = {"tangent", "object"},
         .help = "normals in the low-poly's tangent space (the renderer's basis) or in object space"},
        {.key = "rays", .label = "Rays", .type = ParamType::Choice, .default_value = 0, .choices = {"nearest", "outermost"},
         .help = "nearest: both ways, the hit nearest the low-poly; outermost: one ray inwards from the front distance"},
        {.key = "dilation", .label = "Dilation", .type = ParamType::Int, .default_value = double(d.dilation), .min = 0, .max = 256, .step = 1,
         .help = "gutter texels filled around each UV island"},
        {.key = "ao-rays", .label = "AO rays", .type = ParamType::Int, .default_value = double(d.ao_rays), .min = 1, .max = 1024, .step = 1,
         .help = "ambient occlusion rays per texel"},
        {.key = "ao-distance", .label = "AO distance", .type = ParamType::Float, .default_value = d.ao_distance, .min = 0, .max = 1e9,
         .help = "ambient occlusion ray length (0: 10% of the high-poly's bounds' diagonal)"},
    };
}

ParamSpec bake_bits_param() {
    return {.key = "bits",
            .label = "Bits",
            .type = ParamType::Choice,
            .default_value = 0,
            .choices = {"auto", "8", "16", "32"},
            .help =
                "bits per sample of the map files: 8 or 16 (PNG, TIFF), 16 = half (EXR), 32 = float (TIFF, EXR); "
                "auto: 16-bit heights and 8-bit normals, AO and masks in PNG/TIFF, float in EXR"};
}

int bake_bits(const ParamValues& values) {
    const std::string& b = values.get_choice("bits");
    return b == "auto" ? 0 : std::stoi(b);
}

std::vector<ParamSpec> map_output_params() {
    const MapOutputSettings d;
    return {
        bake_bits_param(),
        {.key = "green",
         .label = "Green",
         .type = ParamType::Choice,
         .default_value = d.green == maps::GreenAxis::OpenGL ? 0.0 : 1.0,
         .choices = {"opengl", "directx"},
         .help = "normal map green: +Y up (OpenGL, Blender) or -Y (DirectX, Unreal); written into the file as its tag"},
        {.key = "max-miss",
         .label = "Max miss %",
         .type = ParamType::Float,
         .default_value = d.max_miss_percent,
         .min = 0,
         .max = 100,
         .help = "share of the UV area (percent) whose rays may miss the high-poly; above it the bake fails (exit 1) "
                 "and writes only --mask-out"},
        {.key = "curvature-radius",
         .label = "Curvature radius",
         .type = ParamType::Float,
         .default_value = d.curvature_radius,
         .min = 0,
         .max = 1e9,
         .help = "--curvature-out: the radius of curvature (world units) shown white (convex) or black (concave); 0 = "
                 "the map's largest curvature is full scale"},
        {.key = "keep-partial",
         .label = "Keep partial",
         .type = ParamType::Bool,
         .default_value = d.keep_partial ? 1.0 : 0.0,
         .help = "write the maps of a bake that missed more than --max-miss anyway (a warning, exit 0)"},
    };
}

void apply_map_output_values(const ParamValues& v, MapOutputSettings& s) {
    s.bits = bake_bits(v);
    s.green = v.get_choice("green") == "directx" ? maps::GreenAxis::DirectX : maps::GreenAxis::OpenGL;
    s.max_miss_percent = v.get("max-miss");
    s.keep_partial = v.get_bool("keep-partial");
    s.curvature_radius = v.get_float("curvature-radius");
}

std::vector<float> high_poly_vertex_curvature(const mesh::Mesh& mesh) {
    std::vector<double> sum(mesh.vertices.size(), 0.0);
    std::vector<int> count(mesh.vertices.size(), 0);
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t i = mesh.indices[t + size_t(e)], j = mesh.indices[t + size_t((e + 1) % 3)];
            const glm::vec3 dp = mesh.vertices[j].position - mesh.vertices[i].position;
            const float len2 = glm::dot(dp, dp);
            if (!(len2 > 0.0f)) continue;
            const double k = double(glm::dot(mesh.vertices[j].normal - mesh.vertices[i].normal, dp)) / double(len2);
            sum[i] += k, sum[j] += k;
            ++count[i], ++count[j];
        }
    std::vector<float> out(mesh.vertices.size(), 0.0f);
    for (size_t v = 0; v < out.size(); ++v) out[v] = count[v] ? float(sum[v] / count[v]) : 0.0f;
    return out;
}

maps::Map baked_curvature_map(const MapBakeResult& result, float radius) {
    float scale = radius;
    if (!(scale > 0.0f)) {
        float largest = 0.0f;
        for (float k : result.curvature.pixels) largest = std::max(largest, std::abs(k));
        scale = largest > 0.0f ? 1.0f / largest : 1.0f;
    }
    maps::Map m;
    m.kind = maps::MapKind::Data;
    m.bits_per_sample = 8;
    m.image = result.curvature;
    for (float& c : m.image.pixels) c = 0.5f + 0.5f * std::clamp(c * scale, -1.0f, 1.0f);
    return m;
}

maps::Map baked_normal_map(const MapBakeResult& result, maps::GreenAxis green) {
    maps::Map m;
    m.image = result.normal;
    m.kind = maps::MapKind::Normal;
    m.bits_per_sample = 32;
    m.green = green;
    if (green == maps::GreenAxis::DirectX)
        for (size_t i = 1; i < m.image.pixels.size(); i += size_t(m.image.channels))
            m.image.pixels[i] = -m.image.pixels[i];
    return m;
}

bool missed_too_much(const MapBakeReport& report, double max_miss_percent) {
    return 100.0 * report.missed_share > max_miss_percent;
}

void check_map_bake_settings(const MapBakeSettings& s) {
    const std::vector<ParamSpec> p = map_bake_params();
    const auto spec = [&p](const char* key) -> const ParamSpec& { return *find_param(p, key); };
    check_value(spec("size"), s.width);
    check_value(spec("size"), s.height);
    if (sample_index(s.samples_per_texel) < 0)  // a choice held as its number: say the number
        throw Error("samples: must be " + describe_allowed(spec("samples")) + ", not '" + std::to_string(s.samples_per_texel) + "'");
    check_value(spec("front"), s.front_distance);
    check_value(spec("back"), s.back_distance);
    check_value(spec("dilation"), s.dilation);
    check_value(spec("ao-rays"), s.ao_rays);
    check_value(spec("ao-distance"), s.ao_distance);
}

ParamValues map_bake_values(const MapBakeSettings& s) {
    ParamValues v("bake", map_bake_params(), "");
    v.set("size", s.width);
    v.set("samples", sample_index(s.samples_per_texel));
    v.set("front", s.front_distance);
    v.set("back", s.back_distance);
    v.set("space", s.normal_space == NormalSpace::Tangent ? 0 : 1);
    v.set("rays", s.ray_mode == RayMode::Nearest ? 0 : 1);
    v.set("dilation", s.dilation);
    v.set("ao-rays", s.ao_rays);
    v.set("ao-distance", s.ao_distance);
    return v;
}

void apply_map_bake_values(const ParamValues& v, MapBakeSettings& s) {
    s.width = s.height = v.get_int("size");
    s.samples_per_texel = std::stoi(v.get_choice("samples"));
    s.front_distance = v.get_float("front");
    s.back_distance = v.get_float("back");
    s.normal_space = v.get_choice("space") == "tangent" ? NormalSpace::Tangent : NormalSpace::Object;
    s.ray_mode = v.get_choice("rays") == "nearest" ? RayMode::Nearest : RayMode::Outermost;
    s.dilation = v.get_int("dilation");
    s.ao_rays = v.get_int("ao-rays");
    s.ao_distance = v.get_float("ao-distance");
}

namespace {

// ---- bake_maps in phases: validate, tangents + UV layout, rasterise, trace a band, dilate --------------------

/// Phase 1: everything that can be checked before any work.
void validate_bake_inputs(const mesh::Mesh& low, const mesh::Mesh& high, const MapBakeSettings& settings) {
    check_map_bake_settings(settings);
    if (low.indices.empty()) throw Error("low-poly: no triangles");
    if (high.indices.empty()) throw Error("high-poly: no triangles");
    if (!low.has_uvs) throw Error("low-poly: has no UVs (needed for baking onto its UV layout)");
    if (settings.cage) {
        const mesh::Mesh& cage = *settings.cage;
        if (cage.indices.size() != low.indices.size() || cage.vertices.size() != low.vertices.size() || cage.indices != low.indices)
            throw Error("cage: topology differs from the low-poly (" + std::to_string(cage.vertices.size()) + " vertices, " +
                        std::to_string(cage.triangle_count()) + " triangles vs " + std::to_string(low.vertices.size()) +
                        " vertices, " + std::to_string(low.triangle_count()) + " triangles)");
    }
}

/// The low-poly in the renderer's tangent basis and its UV layout in texel space.
struct BakeLayout {
    mesh::Mesh low;  ///< compute_tangents keeps the triangle order: triangle f is the input's (and the cage's) f
    std::vector<UvTriangle> uv;
    TexelOwners owners;
    /// Per UV triangle, the triangle across each edge (-1: an island border).
    std::vector<std::array<std::int32_t, 3>> uv_neighbours;
};

/// Phase 2: tangents and the UV triangles (zero-area ones counted, and refused when all are).
BakeLayout tangent_layout(const mesh::Mesh& low_in, int W, int H, MapBakeReport& report) {
    BakeLayout layout;
    layout.low = low_in;
    mesh::compute_tangents(layout.low);
    const mesh::Mesh& low = layout.low;
    const size_t tri_count = low.triangle_count();
    std::vector<UvTriangle>& uv = layout.uv;
    uv.resize(tri_count);
    for (size_t f = 0; f < tri_count; ++f) {
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 t = low.vertices[low.indices[f * 3 + size_t(k)]].uv;
            uv[f].p[k] = glm::vec2(t.x * float(W), (1.0f - t.y) * float(H));
        }
        const glm::vec2 a = uv[f].p[0], b = uv[f].p[1], c = uv[f].p[2];
        uv[f].area2 = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (std::abs(uv[f].area2) < 1e-9f * float(W) * float(H)) {
            uv[f].area2 = 0.0f;
            ++report.zero_area_uv_triangles;
        }
    }
    if (report.zero_area_uv_triangles == tri_count) throw Error("low-poly: every UV triangle has zero area (no UV layout to bake into)");
    if (report.zero_area_uv_triangles)
        report.warnings.push_back(std::to_string(report.zero_area_uv_triangles) +
                                  " low-poly triangles have zero UV area and get no texels");
    return layout;
}

/// Phase 3: which triangle owns each texel, and the layout's warnings (overlaps, hard edges).
void rasterise_layout(BakeLayout& layout, const mesh::Mesh& low_in, const MapBakeSettings& settings, int W, int H,
                      MapBakeReport& report) {
    layout.owners = rasterise_uv_layout(layout.uv, W, H);
    report.texels_covered = layout.owners.covered;
    report.overlapping_texels = layout.owners.overlapping;
    if (layout.owners.overlapping) report.warnings.push_back(uv_overlap_warning(layout.owners));
    report.hard_edges = count_hard_edges(low_in);
    if (report.hard_edges && !settings.cage)
        report.warnings.push_back(std::to_string(report.hard_edges) +
                                  " low-poly edges have split normals (hard edges): rays diverge there and can leave "
                                  "gaps (the seed's figures 5.15-5.16); use a cage or averaged normals");
    layout.uv_neighbours = uv_edge_neighbours(layout.uv);
}

/// How far rays reach (resolved from the settings and the meshes' sizes).
struct RayReach {
    float front = 0, back = 0, ao_distance = 0;
    float offset = 0;    ///< ray start behind the surface point, against self-misses
    float low_diag = 0;  ///< the low-poly's bounds' diagonal
};

/// cos(kCageDivergenceDegrees): a cage ray (from the cage point towards the low-poly point, reversed) further
/// than that from the interpolated low-poly normal is counted as divergent.
const float kCageDivergenceCos = float(std::cos(double(kCageDivergenceDegrees) * 3.14159265358979323846 / 180.0));

struct Sample {
    int texel;         ///< row in the band * W + column
    glm::vec3 N, T;    ///< unnormalised interpolated low-poly normal and tangent (the shader's decode)
    float w;           ///< tangent handedness
    float base, sign;  ///< signed distance from the low-poly (+ outside) = base + sign * t
    bool from_cage = false;  ///< a ray from the cage: a hit from behind means the cage point is inside the high-poly
};
struct Batch {
    std::vector<Sample> samples;
    std::vector<Ray> rays;
    std::vector<float> pivots;
    std::vector<RayHit> hits;
    void clear() {
        samples.clear();
        rays.clear();
        pivots.clear();
    }
};
/// One thread's scratch for a band.
struct BandScratch {
    Batch first, nearest;
    std::vector<glm::vec3> normal_sum;
    std::vector<float> height_sum, ao_sum;
    std::vector<int> hits, ao_count;
    std::vector<float> curvature_sum;
    std::vector<std::uint8_t> cage_diverged;  ///< per band texel: a cage ray left the low-poly normal's cone
    std::vector<std::uint8_t> cage_crossed;   ///< per band texel: a cage ray started inside the high-poly
};

/// Phase 4: one band of texel rows at a time: first every sample's ray, then all of them traced in coherent
/// packets (neighbouring texels' rays start close together and point alike: RayScene::intersect_first /
/// _nearest_to_pivot), then the hits turned into normals, heights and AO. The samples are gathered in tiles
/// of 4x4 samples (4x4 texels at 1 sample, 2x2 at 4, one texel at 16), so each packet of 16 covers a square
/// footprint: 45% more rays per second here than a 16x1 strip. Two batches per band: first-hit rays (from
/// the cage, or Outermost) and nearest-to-the-surface rays (Nearest: one ray through the low-poly point).
/// Distinct bands may be traced on different threads at once (each writes only its own rows).
class BandTracer {
public:
    BandTracer(const BakeLayout& layout, const RayScene& scene, const MapBakeSettings& settings, const RayReach& reach,
               int W, int H, MapBakeResult& result, maps::Image8& hit_mask, const std::vector<float>& vertex_curvature)
        : layout_(layout),
          scene_(scene),
          settings_(settings),
          reach_(reach),
          W_(W),
          H_(H),
          result_(result),
          hit_mask_(hit_mask),
          vertex_curvature_(vertex_curvature),
          grid_(settings.samples_per_texel == 16  ? 4
                : settings.samples_per_texel == 4 ? 2
                                                  : 1),
          ao_per_sample_(std::max(1, settings.ao_rays / (grid_ * grid_))) {}

    int band_rows() const { return 4 / grid_; }
    int bands() const { return (H_ + band_rows() - 1) / band_rows(); }
    /// Traces band `band` into the result; returns the rays traced and adds the band's missed texels to `missed`.
    size_t trace(int band, BandScratch& s, std::atomic<size_t>& missed, std::atomic<size_t>& cage_diverged,
                 std::atomic<size_t>& cage_crossed) const {
        const int y0 = band * band_rows(), rows = std::min(band_rows(), H_ - y0);
        s.cage_diverged.assign(size_t(rows) * size_t(W_), 0);
        s.cage_crossed.assign(size_t(rows) * size_t(W_), 0);
        size_t rays = gather_and_intersect(y0, rows, s);
        rays += shade(y0, rows, s, missed);
        if (settings_.cage) {
            size_t n = 0, crossed = 0;
            for (std::uint8_t d : s.cage_diverged) n += d;
            for (std::uint8_t d : s.cage_crossed) crossed += d;
            cage_diverged.fetch_add(n, std::memory_order_relaxed);
            cage_crossed.fetch_add(crossed, std::memory_order_relaxed);
        }
        return rays;
    }

private:
    struct SamplePoint {
        std::int32_t triangle;
        glm::vec3 barycentric;
    };
    // A supersample near a UV edge may lie in a neighbouring triangle of the island rather than in the texel's
    // owner: walk across UV edges (the edge facing away from the sample) to the triangle that contains it, so
    // the surface is sampled where the sample is; where the walk leaves the island (borders, gutters), clamp
    // the sample to the owner.
    SamplePoint locate_sample(std::int32_t owner, glm::vec2 q) const {
        std::int32_t f = owner;
        for (int step = 0; step < 8; ++step) {
            const glm::vec3 b = barycentric(layout_.uv[size_t(f)], q);
            int outside = 0;  // the corner with the most negative weight: the sample is beyond the edge facing it
            for (int k = 1; k < 3; ++k)
                if (b[k] < b[outside]) outside = k;
            if (b[outside] >= 0.0f) return SamplePoint{f, b};
            const std::int32_t next = layout_.uv_neighbours[size_t(f)][size_t(outside)];
            if (next < 0) break;
            f = next;
        }
        return SamplePoint{owner, clamped_barycentric(layout_.uv[size_t(owner)], q, nullptr)};
    }

    size_t gather_and_intersect(int y0, int rows, BandScratch& s) const {
        const mesh::Mesh& low = layout_.low;
        const int W = W_, grid = grid_, tile_columns = 4 / grid_;
        const float front = reach_.front, back = reach_.back, offset = reach_.offset;
        s.first.clear();
        s.nearest.clear();
        // Texels tile by tile (tile_columns x rows), so that consecutive samples fill square packets.
        const int tiles = (W + tile_columns - 1) / tile_columns, tile_texels = tile_columns * rows;
        for (int n = 0; n < tiles * tile_texels; ++n) {
            const int x0 = (n / tile_texels) * tile_columns, in_tile = n % tile_texels;
            const int x = x0 + in_tile % tile_columns, y = y0 + in_tile / tile_columns;
            if (x >= W) continue;
            const std::int32_t f = layout_.owners.triangle[size_t(y) * size_t(W) + size_t(x)];
            if (f < 0) continue;
            const int texel = (y - y0) * W + x;
            for (int sy = 0; sy < grid; ++sy)
                for (int sx = 0; sx < grid; ++sx) {
                    const glm::vec2 q(float(x) + (float(sx) + 0.5f) / float(grid), float(y) + (float(sy) + 0.5f) / float(grid));
                    const SamplePoint sp = locate_sample(f, q);
                    const glm::vec3 b = sp.barycentric;
                    const std::uint32_t* idx = &low.indices[size_t(sp.triangle) * 3];
                    const mesh::Vertex& v0 = low.vertices[idx[0]];
                    const mesh::Vertex& v1 = low.vertices[idx[1]];
                    const mesh::Vertex& v2 = low.vertices[idx[2]];
                    const glm::vec3 P = b.x * v0.position + b.y * v1.position + b.z * v2.position;
                    const glm::vec3 N = b.x * v0.normal + b.y * v1.normal + b.z * v2.normal;
                    const glm::vec3 T = b.x * glm::vec3(v0.tangent) + b.y * glm::vec3(v1.tangent) + b.z * glm::vec3(v2.tangent);
                    const float w = v0.tangent.w;  // constant over a triangle after compute_tangents
                    const float nlen = glm::length(N);
                    if (!(nlen > 0.0f)) continue;
                    const glm::vec3 dir = N / nlen;
                    if (settings_.cage) {
                        const mesh::Mesh& cage = *settings_.cage;
                        const std::uint32_t* ci = &cage.indices[size_t(sp.triangle) * 3];
                        const glm::vec3 C = b.x * cage.vertices[ci[0]].position + b.y * cage.vertices[ci[1]].position +
                                            b.z * cage.vertices[ci[2]].position;
                        const float len = glm::distance(C, P);
                        if (len > 1e-7f * reach_.low_diag) {
                            // From the cage to the low-poly and on by `back`, first hit; starting a hair behind
                            // the cage so that a surface through the cage itself is hit.
                            const glm::vec3 d = (P - C) / len;
                            if (glm::dot(-d, dir) < kCageDivergenceCos) s.cage_diverged[size_t(texel)] = 1;
                            s.first.samples.push_back({texel, N, T, w, len + offset, -1.0f, true});
                            s.first.rays.push_back({C - d * offset, d, 0.0f, len + back + offset});
                            continue;
                        }
                    }
                    if (settings_.ray_mode == RayMode::Outermost) {
                        // One ray from P + front*N inwards, first hit (Blender's and xNormal's convention).
                        s.first.samples.push_back({texel, N, T, w, front, -1.0f});
                        s.first.rays.push_back({P + dir * front, -dir, 0.0f, front + back});
                    } else {
                        // One ray from P - back*N outwards through P; the hit nearest to P wins, either side.
                        s.nearest.samples.push_back({texel, N, T, w, -back, 1.0f});
                        s.nearest.rays.push_back({P - dir * back, dir, 0.0f, back + front});
                        s.nearest.pivots.push_back(back);
                    }
                }
        }
        for (Batch* batch : {&s.first, &s.nearest}) {
            batch->hits.resize(batch->rays.size());
            if (batch->rays.empty()) continue;
            if (batch->pivots.empty()) scene_.intersect_first(batch->rays.data(), batch->hits.data(), batch->rays.size());
            else scene_.intersect_nearest_to_pivot(batch->rays.data(), batch->pivots.data(), batch->hits.data(), batch->rays.size());
        }
        return s.first.rays.size() + s.nearest.rays.size();
    }

    /// The band's hits into its texels of the maps (AO rays traced here); returns the AO rays.
    size_t shade(int y0, int rows, BandScratch& s, std::atomic<size_t>& missed) const {
        const int W = W_;
        const mesh::Mesh& low = layout_.low;
        const bool want_normals = settings_.bake_normals, want_height = settings_.bake_height, want_ao = settings_.bake_ambient_occlusion;
        size_t ao_rays = 0;
        const size_t band_texels = size_t(rows) * size_t(W);
        s.normal_sum.assign(band_texels, glm::vec3(0.0f));
        s.height_sum.assign(band_texels, 0.0f);
        s.ao_sum.assign(band_texels, 0.0f);
        s.hits.assign(band_texels, 0);
        s.ao_count.assign(band_texels, 0);
        const bool want_curvature = !vertex_curvature_.empty();
        if (want_curvature) s.curvature_sum.assign(band_texels, 0.0f);
        for (const Batch* batch : {&s.first, &s.nearest})
            for (size_t k = 0; k < batch->samples.size(); ++k) {
                const RayHit& hit = batch->hits[k];
                const Sample& smp = batch->samples[k];
                const size_t x = size_t(smp.texel);
                if (!hit.hit) {
                    // A cage ray that missed: if the high-poly lies above the cage point (an open high-poly the
                    // cage dips under), the cage crosses it there. One ray outwards, for misses only.
                    if (smp.from_cage && !s.cage_crossed[x]) {
                        const Ray& ray = batch->rays[k];
                        if (scene_.intersect(ray.origin, -ray.direction, 0.0f, reach_.low_diag).hit)
                            s.cage_crossed[x] = 1;
                    }
                    continue;
                }
                ++s.hits[x];
                const glm::vec3 nh = scene_.normal_at(hit);
                // A cage ray runs inwards; hitting the high-poly from behind means it started inside it: the
                // cage crosses the high-poly there, and the detail above the cage is lost.
                if (smp.from_cage && glm::dot(batch->rays[k].direction, nh) > 0.0f) s.cage_crossed[x] = 1;
                if (want_normals)
                    s.normal_sum[x] += settings_.normal_space == NormalSpace::Tangent ? to_tangent_space(nh, smp.N, smp.T, smp.w) : nh;
                s.height_sum[x] += smp.base + smp.sign * hit.t;
                if (want_curvature) {
                    const std::uint32_t* tri = &scene_.mesh().indices[size_t(hit.triangle) * 3];
                    s.curvature_sum[x] += hit.barycentric.x * vertex_curvature_[tri[0]] +
                                          hit.barycentric.y * vertex_curvature_[tri[1]] +
                                          hit.barycentric.z * vertex_curvature_[tri[2]];
                }
                if (want_ao) {
                    const glm::vec3 hp = scene_.position_at(hit);
                    const glm::vec3 origin = hp + nh * (1e-4f * reach_.low_diag);
                    const size_t i = size_t(y0) * size_t(W) + x;
                    for (int r = 0; r < ao_per_sample_; ++r) {
                        const std::uint32_t seed = ao_seed(i, k, r);
                        const glm::vec3 d = cosine_direction(nh, hash01(seed), hash01(seed ^ 0x9e3779b9u));
                        s.ao_sum[x] += scene_.occluded(origin, d, 0.0f, reach_.ao_distance) ? 0.0f : 1.0f;
                        ++s.ao_count[x];
                        ++ao_rays;
                    }
                }
            }
        for (int t = 0; t < W * rows; ++t) {
            const int x = t % W, y = y0 + t / W;
            const std::int32_t f = layout_.owners.triangle[size_t(y) * size_t(W) + size_t(x)];
            if (f < 0) continue;
            result_.coverage.at(x, y) = 255;
            const size_t xi = size_t(t);
            if (s.hits[xi] == 0) {
                result_.miss_mask.at(x, y) = 255;
                missed.fetch_add(1, std::memory_order_relaxed);
                // Misses keep the neutral value: flat in tangent space, the low-poly normal in object space.
                glm::vec3 flat(0, 0, 1);
                if (settings_.normal_space == NormalSpace::Object) {
                    const std::uint32_t* idx = &low.indices[size_t(f) * 3];
                    const glm::vec3 b = clamped_barycentric(layout_.uv[size_t(f)], glm::vec2(float(x) + 0.5f, float(y) + 0.5f), nullptr);
                    flat = glm::normalize(b.x * low.vertices[idx[0]].normal + b.y * low.vertices[idx[1]].normal +
                                          b.z * low.vertices[idx[2]].normal);
                }
                for (int k = 0; k < 3; ++k) result_.normal.at(x, y, k) = flat[k];
                continue;
            }
            hit_mask_.at(x, y) = 255;
            const glm::vec3 sum = s.normal_sum[xi];
            const glm::vec3 n = glm::length(sum) > 0.0f ? glm::normalize(sum) : glm::vec3(0, 0, 1);
            for (int k = 0; k < 3; ++k) result_.normal.at(x, y, k) = n[k];
            if (want_height) result_.height.at(x, y) = s.height_sum[xi] / float(s.hits[xi]);
            if (s.ao_count[xi]) result_.ambient_occlusion.at(x, y) = s.ao_sum[xi] / float(s.ao_count[xi]);
            if (want_curvature) result_.curvature.at(x, y) = s.curvature_sum[xi] / float(s.hits[xi]);
        }
        return ao_rays;
    }

    const BakeLayout& layout_;
    const RayScene& scene_;
    const MapBakeSettings& settings_;
    const RayReach reach_;
    const int W_, H_;
    MapBakeResult& result_;
    maps::Image8& hit_mask_;
    const std::vector<float>& vertex_curvature_;  ///< per high-poly vertex; empty unless bake_curvature
    const int grid_, ao_per_sample_;
};

/// Phase 5: dilate from the texels that hit into the gutters; missed texels in the layout keep their neutral
/// value (they stay visible in the miss mask). Without dilation, texels outside the layout get the flat normal.
void dilate_results(MapBakeResult& result, const maps::Image8& hit_mask, const MapBakeSettings& settings, size_t texels_missed) {
    const bool want_normals = settings.bake_normals, want_height = settings.bake_height, want_ao = settings.bake_ambient_occlusion;
    if (settings.dilation <= 0) {
        if (want_normals)
            for (size_t i = 0; i < result.coverage.pixels.size(); ++i)
                if (!result.coverage.pixels[i]) result.normal.pixels[i * 3 + 2] = 1.0f;
        return;
    }
    std::vector<size_t> missed_texels;
    if (texels_missed)
        for (size_t i = 0; i < result.miss_mask.pixels.size(); ++i)
            if (result.miss_mask.pixels[i]) missed_texels.push_back(i);
    const auto run = [&](maps::ImageF& img) {
        const size_t c = size_t(img.channels);
        std::vector<float> kept(missed_texels.size() * c);
        for (size_t m = 0; m < missed_texels.size(); ++m)
            for (size_t k = 0; k < c; ++k) kept[m * c + k] = img.pixels[missed_texels[m] * c + k];
        maps::Image8 v = hit_mask;
        dilate(img, v, settings.dilation);
        for (size_t m = 0; m < missed_texels.size(); ++m)
            for (size_t k = 0; k < c; ++k) img.pixels[missed_texels[m] * c + k] = kept[m * c + k];
    };
    if (want_normals) {
        run(result.normal);
        // Dilated texels hold means of unit normals: renormalise them (the others are unit already).
        for (size_t i = 0; i < hit_mask.pixels.size(); ++i) {
            if (hit_mask.pixels[i]) continue;
            float* p = &result.normal.pixels[i * 3];
            const glm::vec3 n(p[0], p[1], p[2]);
            const float len = glm::length(n);
            const glm::vec3 u = len > 0.0f ? n / len : glm::vec3(0, 0, 1);
            p[0] = u.x, p[1] = u.y, p[2] = u.z;
        }
    }
    if (want_height) run(result.height);
    if (want_ao) run(result.ambient_occlusion);
    if (settings.bake_curvature) run(result.curvature);
}

}  // namespace

MapBakeResult bake_maps(const mesh::Mesh& low_in, const mesh::Mesh& high, const MapBakeSettings& settings) {
    const int W = settings.width, H = settings.height;
    validate_bake_inputs(low_in, high, settings);
    const auto start = Clock::now();
    MapBakeResult result;
    MapBakeReport& report = result.report;
    report.width = W;
    report.height = H;

    BakeLayout layout = tangent_layout(low_in, W, H, report);
    RayReach reach;
    reach.low_diag = bounds_diagonal(low_in);
    reach.front = settings.front_distance > 0.0f ? settings.front_distance : 0.05f * reach.low_diag;
    reach.back = settings.back_distance > 0.0f ? settings.back_distance : reach.front;
    reach.ao_distance = settings.ao_distance > 0.0f ? settings.ao_distance : 0.1f * bounds_diagonal(high);
    reach.offset = 1e-5f * reach.low_diag;
    report.front_distance = reach.front;
    report.back_distance = reach.back;
    rasterise_layout(layout, low_in, settings, W, H, report);

    const auto bvh_start = Clock::now();
    report.layout_seconds = std::chrono::duration<double>(bvh_start - start).count();
    const RayScene scene(high);
    report.bvh_build_seconds = scene.build_seconds();
    const auto bvh_time = Clock::now() - bvh_start;

    result.normal = maps::ImageF(W, H, 3, 0.0f);
    // Only the requested maps are allocated (at 1024^2 and up, zero-filling memory is a visible cost).
    if (settings.bake_height) result.height = maps::ImageF(W, H, 1, 0.0f);
    if (settings.bake_ambient_occlusion) result.ambient_occlusion = maps::ImageF(W, H, 1, 1.0f);
    if (settings.bake_curvature) result.curvature = maps::ImageF(W, H, 1, 0.0f);
    const std::vector<float> vertex_curvature =
        settings.bake_curvature ? high_poly_vertex_curvature(high) : std::vector<float>{};
    result.coverage = maps::Image8(W, H, 1, 0);
    result.miss_mask = maps::Image8(W, H, 1, 0);
    maps::Image8 hit_mask(W, H, 1, 0);

    const BandTracer tracer(layout, scene, settings, reach, W, H, result, hit_mask, vertex_curvature);
    tbb::enumerable_thread_specific<BandScratch> scratch;
    std::atomic<size_t> rays{0}, rows_done{0}, missed{0}, cage_diverged{0}, cage_crossed{0};
    std::mutex progress_mutex;
    int last_percent = -1;
    std::atomic<bool> stop{false};
    const auto trace_start = Clock::now();
    tbb::parallel_for(0, tracer.bands(), [&](int band) {
        if (stop.load(std::memory_order_relaxed) || (settings.cancelled && settings.cancelled())) {
            stop.store(true, std::memory_order_relaxed);
            return;
        }
        rays.fetch_add(tracer.trace(band, scratch.local(), missed, cage_diverged, cage_crossed),
                       std::memory_order_relaxed);
        const size_t rows = size_t(std::min(tracer.band_rows(), H - band * tracer.band_rows()));
        const size_t done = rows_done.fetch_add(rows) + rows;
        if (settings.progress) {
            const int percent = int(100 * done / size_t(H));
            std::lock_guard<std::mutex> lock(progress_mutex);
            if (percent > last_percent) {
                last_percent = percent;
                settings.progress(double(done) / double(H));
            }
        }
    });
    if (stop.load()) throw Cancelled();

    const auto dilate_start = Clock::now();
    report.trace_seconds = std::chrono::duration<double>(dilate_start - trace_start).count();
    report.texels_missed = missed.load();
    report.missed_share = report.texels_covered ? double(report.texels_missed) / double(report.texels_covered) : 0.0;
    report.rays = rays.load();
    report.cage_divergent_texels = cage_diverged.load();
    if (report.cage_divergent_texels) {
        std::ostringstream w;
        w.setf(std::ios::fixed);
        w.precision(2);
        w << report.cage_divergent_texels << " texels ("
          << 100.0 * double(report.cage_divergent_texels) / double(std::max<size_t>(1, report.texels_covered))
          << "% of the UV area) have cage rays more than " << std::defaultfloat << kCageDivergenceDegrees
          << " degrees from the low-poly normal (or from inside the low-poly): the cage is skewed there";
        report.warnings.push_back(w.str());
    }
    report.cage_crossing_texels = cage_crossed.load();
    if (report.cage_crossing_texels) {
        std::ostringstream w;
        w.setf(std::ios::fixed);
        w.precision(2);
        w << report.cage_crossing_texels << " texels ("
          << 100.0 * double(report.cage_crossing_texels) / double(std::max<size_t>(1, report.texels_covered))
          << "% of the UV area) have cage rays that start inside the high-poly: the cage crosses it there (push the "
             "cage out past the high-poly)";
        report.warnings.push_back(w.str());
    }
    if (report.texels_missed)
        report.warnings.push_back(std::to_string(report.texels_missed) +
                                  " texels missed the high-poly; raise front/back or use a cage (see the miss mask)");
    dilate_results(result, hit_mask, settings, report.texels_missed);
    report.dilate_seconds = std::chrono::duration<double>(Clock::now() - dilate_start).count();
    report.bake_seconds = std::chrono::duration<double>(Clock::now() - start - bvh_time).count();
    return result;
}

maps::ImageF normalised_bake_height(const MapBakeResult& result) {
    maps::ImageF h = result.height;
    const float front = result.report.front_distance, back = result.report.back_distance;
    for (float& v : h.pixels) v = std::clamp((v + back) / std::max(front + back, 1e-30f), 0.0f, 1.0f);
    return h;
}

}  // namespace relief::bake
