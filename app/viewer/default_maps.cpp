// SPDX-License-Identifier: MIT
#include "app/viewer/default_maps.h"

#include "maps/normal_encoding.h"

#include <algorithm>
#include <cmath>

namespace relief::viewer {

namespace {

// Tiling bricks: 4 courses per tile, 2 bricks per course, every other course shifted by half a brick.
float brick_height(float u, float v) {
    const float courses = 4.0f, per_course = 2.0f;
    const float row = std::floor(v * courses);
    const float fu = u * per_course + (std::fmod(row, 2.0f) == 0.0f ? 0.0f : 0.5f);
    const float x = fu - std::floor(fu), y = v * courses - row;
    // Distance to the brick's edge in UV units (a brick is 1/per_course wide and 1/courses tall).
    const float edge = std::min({x / per_course, (1.0f - x) / per_course, y / courses, (1.0f - y) / courses});
    const float mortar = 0.012f, bevel = 0.025f;
    if (edge < mortar) return 0.35f;
    return 0.35f + 0.65f * std::clamp((edge - mortar) / bevel, 0.0f, 1.0f);
}

}  // namespace

DefaultMaps make_default_maps(int size) {
    DefaultMaps out{maps::ImageF(size, size, 1), maps::ImageF(size, size, 3), "default: bricks (built in)"};
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            // Row 0 is the top of the image, v = 1.
            out.height.at(x, y) = brick_height((float(x) + 0.5f) / float(size), 1.0f - (float(y) + 0.5f) / float(size));
        }
    }
    // Central differences; +v is towards row 0, so dh/dv = (h(y-1) - h(y+1)) / 2.
    const float strength = 6.0f;
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const auto h = [&](int xx, int yy) { return out.height.at((xx + size) % size, (yy + size) % size); };
            const float du = 0.5f * (h(x + 1, y) - h(x - 1, y)) * strength;
            const float dv = 0.5f * (h(x, y - 1) - h(x, y + 1)) * strength;
            const float len = std::sqrt(du * du + dv * dv + 1.0f);
            const float n[3] = {-du / len, -dv / len, 1.0f / len};
            for (int c = 0; c < 3; ++c) out.normal.at(x, y, c) = float(maps::encode_normal_component(n[c])) / 255.0f;
        }
    }
    return out;
}

}  // namespace relief::viewer
