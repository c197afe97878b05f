// SPDX-License-Identifier: MIT
// The bake benchmark (docs/BENCHMARKS.md, "Baking"). Makes a displaced UV sphere of about one million
// triangles (high) and a 64x32 UV sphere (low), writes both as OBJ (so Blender can bake the same pair:
// bench/bake/blender_bake.py), loads the high-poly OBJ back (load time), then bakes normals at 1024^2
// with 4 samples per texel and reports BVH build, bake time and rays/s. The "floor" is the same rays
// cast with nothing else done (Embree's ray rate for exactly this workload) plus the BVH build.
//   bench_bake OUT_DIR [--size N] [--samples N] [--segments N]
#include "bake/map_baker.h"
#include "bake/ray_scene.h"
#include "core/huge_pages.h"
#include "maps/image_io.h"
#include "maps/normal_encoding.h"
#include "mesh/mesh_io.h"
#include "mesh/primitives.h"
#include "mesh/tangents.h"

#include <tbb/parallel_for.h>

#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

using namespace relief;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
/// CPU seconds of this process (all threads): comparable across runs on a shared, noisy machine.
static double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

static mesh::Mesh displaced_sphere(int segments) {
    mesh::Mesh m = mesh::make_uv_sphere(1.0f, segments, segments / 2);
    for (mesh::Vertex& v : m.vertices) {
        const glm::vec3 n = glm::normalize(v.position);
        const float theta = std::acos(std::clamp(n.y, -1.0f, 1.0f)), phi = std::atan2(n.x, n.z);
        v.position = n * (1.0f + 0.03f * std::sin(12.0f * phi) * std::sin(8.0f * theta) + 0.01f * std::sin(40.0f * phi + 30.0f * theta));
    }
    mesh::compute_vertex_normals(m);
    m.has_uvs = false;
    return m;
}

int main(int argc, char** argv) {
    // As `relief` does (core/huge_pages.h); RELIEF_NO_HUGE_PAGES=1 measures without.
    relief::restart_with_huge_page_malloc(argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_bake OUT_DIR [--size N] [--samples N] [--segments N]\n");
        return 2;
    }
    const std::string dir = argv[1];
    int size = 1024, samples = 4, segments = 1000;
    bool outermost = false;
    for (int i = 2; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--size")) size = std::atoi(argv[i + 1]);
        if (!std::strcmp(argv[i], "--samples")) samples = std::atoi(argv[i + 1]);
        if (!std::strcmp(argv[i], "--segments")) segments = std::atoi(argv[i + 1]);
        if (!std::strcmp(argv[i], "--rays")) outermost = !std::strcmp(argv[i + 1], "outermost");
    }
    auto t = Clock::now();
    std::error_code ec;
    const bool reuse = std::getenv("BENCH_REUSE") && std::filesystem::exists(dir + "/bench_high.obj", ec);
    if (!reuse) {
        const mesh::Mesh high_generated = displaced_sphere(segments);
        const mesh::Mesh low_generated = mesh::make_uv_sphere(1.0f, 64, 32);
        std::printf("generate: high %zu triangles, low %zu triangles (%.2f s)\n", high_generated.triangle_count(),
                    low_generated.triangle_count(), since(t));
        t = Clock::now();
        mesh::save_obj(dir + "/bench_high.obj", high_generated);
        mesh::save_obj(dir + "/bench_low.obj", low_generated);
        std::printf("write OBJ: %.2f s\n", since(t));
    }
    const mesh::Mesh low = mesh::load_mesh(dir + "/bench_low.obj").mesh;
    t = Clock::now();
    const double load_cpu0 = cpu_seconds();
    const mesh::LoadedMesh loaded = mesh::load_mesh(dir + "/bench_high.obj");
    const double load_s = since(t), load_cpu_s = cpu_seconds() - load_cpu0;
    std::printf("load high OBJ (Relief's reader): %.2f s (%.2f s CPU)  [%s]\n", load_s, load_cpu_s, loaded.report.summary().c_str());
    double load_assimp_s = 0.0;
    if (!std::getenv("BENCH_SKIP_ASSIMP")) {
        t = Clock::now();
        const double cpu0 = cpu_seconds();
        const mesh::LoadedMesh via_assimp = mesh::load_mesh(dir + "/bench_high.obj", {.assimp_for_obj = true});
        load_assimp_s = since(t);
        std::printf("load high OBJ (Assimp): %.2f s (%.2f s CPU)  [%zu triangles]\n", load_assimp_s, cpu_seconds() - cpu0,
                    via_assimp.mesh.triangle_count());
    }
    const mesh::Mesh& high = loaded.mesh;

    bake::MapBakeSettings s;
    s.width = s.height = size;
    s.samples_per_texel = samples;
    s.front_distance = s.back_distance = 0.08f;
    s.dilation = 4;
    s.ray_mode = outermost ? bake::RayMode::Outermost : bake::RayMode::Nearest;
    s.progress = [](double f) {
        const int w = 40, filled = int(f * w + 0.5);
        std::fprintf(stderr, "\rbake [%s%s] %3d%%", std::string(size_t(filled), '#').c_str(), std::string(size_t(w - filled), '.').c_str(), int(f * 100 + 0.5));
        if (f >= 1.0) std::fprintf(stderr, "\n");
    };
    if (std::getenv("BENCH_SKIP_BAKE")) return 0;
    t = Clock::now();
    const double cpu0 = cpu_seconds();
    const bake::MapBakeResult r = bake::bake_maps(low, high, s);
    const double total_s = since(t), total_cpu_s = cpu_seconds() - cpu0;
    std::printf("%s\n", r.report.summary().c_str());
    // bake_step_s is what Blender's bake step is compared with: the whole bake_maps call, BVH build included.
    std::printf("RESULT mode=%s bake_step_s=%.3f bake_step_cpu_s=%.3f bvh_build_s=%.3f bake_without_bvh_s=%.3f layout_s=%.3f "
                "rays_s=%.3f dilate_s=%.3f rays=%zu mrays_per_s=%.2f load_obj_s=%.2f load_obj_assimp_s=%.2f huge_pages=%s\n",
                outermost ? "outermost" : "nearest", total_s, total_cpu_s, r.report.bvh_build_seconds, r.report.bake_seconds,
                r.report.layout_seconds, r.report.trace_seconds, r.report.dilate_seconds, r.report.rays,
                r.report.rays_per_second() / 1e6, load_s, load_assimp_s, std::getenv("RELIEF_NO_HUGE_PAGES") ? "no" : "yes");
    if (std::getenv("BENCH_SKIP_FLOOR")) return 0;
    maps::Image8 img(size, size, 3);
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = maps::encode_normal_component(r.normal.pixels[i]);
    maps::save_png(dir + "/bench_relief_normal.png", img);

    // Floor: the bake's rays (one per sample, in the bake's order) traced with nothing else done, in each
    // mode's packet query, plus the same outermost rays one at a time (rtcIntersect1) for the packet gain.
    // Sample points: the low sphere's surface along each texel's direction (the UV sphere's map is
    // longitude x latitude), enough to reproduce the bake's ray distribution.
    const float reach = 0.08f;
    std::vector<bake::Ray> outer_rays, nearest_rays;
    std::vector<float> pivots;
    const size_t ray_count = size_t(size) * size_t(size) * size_t(samples);
    outer_rays.reserve(ray_count);
    nearest_rays.reserve(ray_count);
    pivots.assign(ray_count, reach);
    const int grid = samples == 16 ? 4 : samples == 4 ? 2 : 1;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int sy = 0; sy < grid; ++sy)
                for (int sx = 0; sx < grid; ++sx) {
                    const float u = (float(x) + (float(sx) + 0.5f) / float(grid)) / float(size);
                    const float v = 1.0f - (float(y) + (float(sy) + 0.5f) / float(grid)) / float(size);
                    const float phi = 2.0f * 3.14159265f * u, theta = 3.14159265f * (1.0f - v);
                    const glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
                    outer_rays.push_back({n * (1.0f + reach), -n, 0.0f, 2.0f * reach});
                    nearest_rays.push_back({n * (1.0f - reach), n, 0.0f, 2.0f * reach});
                }
    constexpr size_t kRow = 4096;  // the bake traces a texel row per task
    const auto floor_run = [&](const char* label, const bake::RayScene& scene, auto&& trace) {
        std::vector<bake::RayHit> hits(ray_count);
        t = Clock::now();
        const double cpu_start = cpu_seconds();
        tbb::parallel_for(tbb::blocked_range<size_t>(0, ray_count, kRow), [&](const tbb::blocked_range<size_t>& range) {
            trace(range.begin(), range.end() - range.begin(), hits.data() + range.begin());
        });
        const double wall = since(t), cpu = cpu_seconds() - cpu_start;
        size_t hit_count = 0;
        for (const bake::RayHit& h : hits) hit_count += h.hit;
        std::printf("FLOOR %s rays=%zu rays_only_s=%.3f rays_only_cpu_s=%.3f mrays_per_s=%.2f bvh_build_s=%.3f floor_s=%.3f (hits %zu)\n",
                    label, ray_count, wall, cpu, double(ray_count) / wall / 1e6, scene.build_seconds(), wall + scene.build_seconds(),
                    hit_count);
    };
    for (const auto& [robust, fast] : {std::pair{true, true}, std::pair{true, false}, std::pair{false, true}}) {
        const double build_cpu0 = cpu_seconds();
        const bake::RayScene scene(high, {.robust = robust, .fast_build = fast});
        std::printf("scene robust=%d fast_build=%d: build %.3f s (%.3f CPU s)\n", int(robust), int(fast), scene.build_seconds(),
                    cpu_seconds() - build_cpu0);
        floor_run("outermost-packets", scene, [&](size_t first, size_t n, bake::RayHit* out) {
            scene.intersect_first(outer_rays.data() + first, out, n);
        });
        floor_run("nearest-packets", scene, [&](size_t first, size_t n, bake::RayHit* out) {
            scene.intersect_nearest_to_pivot(nearest_rays.data() + first, pivots.data() + first, out, n);
        });
        if (robust && fast)
            floor_run("outermost-single-rays", scene, [&](size_t first, size_t n, bake::RayHit* out) {
                for (size_t i = 0; i < n; ++i) {
                    const bake::Ray& ray = outer_rays[first + i];
                    out[i] = scene.intersect(ray.origin, ray.direction, ray.t_near, ray.t_far);
                }
            });
    }
    return 0;
}
