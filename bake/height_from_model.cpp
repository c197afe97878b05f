// SPDX-License-Identifier: MIT
#include "bake/height_from_model.h"

#include "bake/map_baker.h"
#include "bake/ray_scene.h"
#include "core/error.h"

#include <glm/gtc/matrix_transform.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace relief::bake {

glm::vec3 HeightView::pixel_point(float x, float y) const {
    const float n = float(resolution);
    return center + right * ((x + 0.5f) / n - 0.5f) * extent + up * (0.5f - (y + 0.5f) / n) * extent;
}

glm::mat4 HeightView::view_matrix() const {
    // Rows: right, up, -forward (the camera looks down its -z); the origin is `center`.
    glm::mat4 m(1.0f);
    const glm::vec3 back = -forward;
    for (int c = 0; c < 3; ++c) {
        m[c][0] = right[c];
        m[c][1] = up[c];
        m[c][2] = back[c];
    }
    m[3] = glm::vec4(-glm::dot(right, center), -glm::dot(up, center), -glm::dot(back, center), 1.0f);
    return m;
}

glm::mat4 HeightView::projection_matrix(float margin) const {
    const float h = 0.5f * extent;
    // Camera-space z = -depth, so glm::ortho's near/far are the depths.
    return glm::ortho(-h, h, -h, h, near_depth - margin, far_depth + margin);
}

std::vector<ParamSpec> height_bake_params() {
    return {
        {.key = "resolution",
         .label = "Resolution",
         .type = ParamType::Int,
         .default_value = 512,
         .min = double(kMinHeightResolution),
         .max = double(kMaxHeightResolution),
         .step = 16,
         .help = "image side in pixels"},
        {.key = "method",
         .label = "Method",
         .type = ParamType::Choice,
         .default_value = 0,
         .choices = {"depth", "rays"},
         .help =
             "depth: the GPU depth buffer (misses black); rays: ray casting from a mid-height plane (misses neutral)"},
        bake_bits_param(),
        {.key = "ray-distance",
         .label = "Ray distance",
         .type = ParamType::Float,
         .default_value = 0,
         .min = 0,
         .max = 1e9,
         .help = "rays: half the segment length around the mid plane (0: half the model's depth)"},
        {.key = "neutral",
         .label = "Neutral level",
         .type = ParamType::Int,
         .default_value = -1,
         .min = -1,
         .max = 65535,
         .step = 1,
         .help = "level written where nothing is hit in 8/16-bit files (-1: 127 / 32767 by bits; the depth method "
                 "writes 0; float files: 0.5, the depth method 0)"},
    };
}

HeightView fit_height_view(const mesh::Mesh& mesh, glm::vec3 direction, int resolution, float padding) {
    check_value(*find_param(height_bake_params(), "resolution"), resolution);
    if (!(glm::length(direction) > 1e-12f)) throw Error("direction: must not be zero");
    if (mesh.vertices.empty() || mesh.indices.empty()) throw Error("height map: the mesh has no triangles");
    HeightView v;
    v.resolution = resolution;
    v.forward = glm::normalize(direction);
    // Up: world +Y projected onto the image plane, unless looking (nearly) along Y; then -Z (from above)
    // or +Z (from below), which makes the top view read like the plane primitive's UV layout.
    glm::vec3 up_hint(0, 1, 0);
    if (std::abs(v.forward.y) > 0.99f) up_hint = v.forward.y < 0.0f ? glm::vec3(0, 0, -1) : glm::vec3(0, 0, 1);
    v.up = glm::normalize(up_hint - glm::dot(up_hint, v.forward) * v.forward);
    v.right = glm::normalize(glm::cross(v.forward, v.up));
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (std::uint32_t i : mesh.indices) {
        const glm::vec3 p = mesh.vertices[i].position;
        const glm::vec3 q(glm::dot(p, v.right), glm::dot(p, v.up), glm::dot(p, v.forward));
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    const glm::vec3 mid = 0.5f * (lo + hi);
    v.center = mid.x * v.right + mid.y * v.up + mid.z * v.forward;
    v.extent = std::max(hi.x - lo.x, hi.y - lo.y) * (1.0f + padding);
    if (!(v.extent > 0.0f)) v.extent = std::max(1e-6f, hi.z - lo.z);
    v.near_depth = lo.z - mid.z;
    v.far_depth = hi.z - mid.z;
    return v;
}

size_t HeightMap::hit_count() const {
    return size_t(std::count_if(hit.pixels.begin(), hit.pixels.end(), [](std::uint8_t m) { return m != 0; }));
}

HeightMap ray_cast_height_map(const mesh::Mesh& mesh, const HeightView& view, float ray_distance) {
    const RayScene scene(mesh);
    const int n = view.resolution;
    HeightMap out{maps::ImageF(n, n, 1, 0.0f), maps::Image8(n, n, 1, 0)};
    const float mid = 0.5f * (view.near_depth + view.far_depth);
    const float d = ray_distance > 0.0f ? ray_distance : std::max(0.5f * (view.far_depth - view.near_depth), 1e-7f);
    // A hair of slack so that the extreme points (exactly at near/far) are hit despite rounding.
    const float slack = 1e-5f * d;
    tbb::parallel_for(0, n, [&](int y) {
        for (int x = 0; x < n; ++x) {
            const glm::vec3 start = view.pixel_point(float(x), float(y)) + view.forward * (mid - d - slack);
            const RayHit hit = scene.intersect(start, view.forward, 0.0f, 2.0f * (d + slack));
            if (!hit.hit) continue;
            const float t = hit.t - slack;  // distance from the segment's start at mid - d
            out.height.at(x, y) = std::clamp((2.0f * d - t) / (2.0f * d), 0.0f, 1.0f);
            out.hit.at(x, y) = 255;
        }
    });
    return out;
}

std::uint32_t height_level(float h, int bits) {
    const float top = float((1u << bits) - 1u);
    return std::uint32_t(std::lround(std::clamp(h, 0.0f, 1.0f) * top));
}

std::uint32_t neutral_level(int bits) { return ((1u << bits) - 1u) / 2u; }

maps::Image8 quantise_height8(const HeightMap& map, std::uint32_t miss_level) {
    maps::Image8 img(map.height.width, map.height.height, 1);
    for (size_t i = 0; i < img.pixels.size(); ++i)
        img.pixels[i] = std::uint8_t(map.hit.pixels[i] ? height_level(map.height.pixels[i], 8) : std::min(miss_level, 255u));
    return img;
}

maps::Image16 quantise_height16(const HeightMap& map, std::uint32_t miss_level) {
    maps::Image16 img(map.height.width, map.height.height, 1);
    for (size_t i = 0; i < img.pixels.size(); ++i)
        img.pixels[i] = std::uint16_t(map.hit.pixels[i] ? height_level(map.height.pixels[i], 16) : std::min(miss_level, 65535u));
    return img;
}

}  // namespace relief::bake
