// SPDX-License-Identifier: MIT
// The bake benchmark (docs/BENCHMARKS.md, "Baking"). Makes a displaced UV sphere of about one million
// triangles (high) and a 64x32 UV sphere (low), writes both as OBJ (so Blender can bake the same pair:
// bench/bake/blender_bake.py), loads the high-poly OBJ back (load time), then bakes normals at 1024^2
// with 4 samples per texel and reports BVH build, bake time and rays/s. The "floor" is the same rays
// cast with nothing else done (Embree's ray rate for exactly this workload) plus the BVH build.
//   bench_bake OUT_DIR [--size N] [--samples N] [--segments N]
#include "bake/map_baker.h"
#include "bake/ray_scene.h"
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
    std::printf("RESULT bake_step_s=%.3f bvh_build_s=%.3f total_s=%.3f total_cpu_s=%.3f rays=%zu mrays_per_s=%.2f load_obj_s=%.2f "
                "load_obj_assimp_s=%.2f\n",
                r.report.bake_seconds, r.report.bvh_build_seconds, total_s, total_cpu_s, r.report.rays, r.report.rays_per_second() / 1e6,
                load_s, load_assimp_s);
    if (std::getenv("BENCH_SKIP_FLOOR")) return 0;
    maps::Image8 img(size, size, 3);
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = maps::encode_normal_component(r.normal.pixels[i]);
    maps::save_png(dir + "/bench_relief_normal.png", img);

    // Floor: the bake's own rays (two per sample from the same points), nothing else.
    mesh::Mesh framed = low;
    mesh::compute_tangents(framed);
    struct Ray {
        glm::vec3 origin, dir;
    };
    std::vector<Ray> rays;
    rays.reserve(size_t(size) * size_t(size) * size_t(samples));
    // Sample points: the low sphere's surface along each texel's direction (the UV sphere's map is
    // longitude x latitude), enough to reproduce the bake's ray distribution.
    const int grid = samples == 16 ? 4 : samples == 4 ? 2 : 1;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int sy = 0; sy < grid; ++sy)
                for (int sx = 0; sx < grid; ++sx) {
                    const float u = (float(x) + (float(sx) + 0.5f) / float(grid)) / float(size);
                    const float v = 1.0f - (float(y) + (float(sy) + 0.5f) / float(grid)) / float(size);
                    const float phi = 2.0f * 3.14159265f * u, theta = 3.14159265f * (1.0f - v);
                    const glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
                    rays.push_back({n, n});
                }
    for (const auto& [robust, fast] : {std::pair{true, true}, std::pair{true, false}, std::pair{false, true}, std::pair{false, false}}) {
        const double build_cpu0 = cpu_seconds();
        const bake::RayScene scene(high, {.robust = robust, .fast_build = fast});
        const double build_cpu_s = cpu_seconds() - build_cpu0;
        std::atomic<size_t> hits{0};
        t = Clock::now();
        const double floor_cpu0 = cpu_seconds();
        tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 4096), [&](const tbb::blocked_range<size_t>& range) {
            size_t h = 0;
            for (size_t i = range.begin(); i != range.end(); ++i) {
                const Ray& ray = rays[i];
                h += scene.intersect(ray.origin, ray.dir, 0.0f, 0.08f).hit;
                h += scene.intersect(ray.origin, -ray.dir, 0.0f, 0.08f).hit;
            }
            hits += h;
        });
        const double floor_rays_s = since(t), floor_cpu_s = cpu_seconds() - floor_cpu0;
        std::printf("FLOOR rays=%zu rays_only_s=%.3f rays_only_cpu_s=%.3f mrays_per_s=%.2f bvh_build_s=%.3f floor_s=%.3f (hits %zu)\n",
                    2 * rays.size(), floor_rays_s, floor_cpu_s, double(2 * rays.size()) / floor_rays_s / 1e6, scene.build_seconds(),
                    floor_rays_s + scene.build_seconds(), hits.load());

        std::printf("  (robust=%d fast_build=%d build_cpu_s=%.3f)\n", int(robust), int(fast), build_cpu_s);
    }
    return 0;
}
