// SPDX-License-Identifier: MIT
#pragma once
// What the wireframe and fetch-view tests count in a picture: pixels near a colour (within some codes per
// channel), over the whole image, in a band of columns or over the background (alpha 0), and the lines a row
// crosses (runs of such pixels).
#include "maps/image.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace relief::test {

/// The 8-bit codes a target stores for sRGB `color` (0..1 each), rounded to the nearest code.
inline glm::vec3 srgb_codes(glm::vec3 color) {
    return {float(std::lround(color.r * 255.0f)), float(std::lround(color.g * 255.0f)),
            float(std::lround(color.b * 255.0f))};
}

/// Whether R, G and B of `image` at (x, y) are each within `tolerance` codes of `codes`.
inline bool pixel_near(const maps::Image8& image, int x, int y, glm::vec3 codes, float tolerance) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(float(image.at(x, y, c)) - codes[c]) > tolerance) return false;
    return true;
}

/// Pixels near `codes` (pixel_near) in columns [x0, x1) of every row; x1 < 0: to the right edge.
inline int count_pixels_near(const maps::Image8& image, glm::vec3 codes, float tolerance, int x0 = 0, int x1 = -1) {
    if (x1 < 0) x1 = image.width;
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = x0; x < x1; ++x) n += pixel_near(image, x, y, codes, tolerance);
    return n;
}

/// Pixels near `codes` where the picture shows the background (alpha 0: panes clear to it). RGBA images.
inline int count_pixels_near_over_background(const maps::Image8& image, glm::vec3 codes, float tolerance) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) n += image.at(x, y, 3) == 0 && pixel_near(image, x, y, codes, tolerance);
    return n;
}

/// The lines row y crosses strictly inside its covered span (alpha > 0; RGBA images): runs of pixels near
/// `codes`, the runs touching either end of the span (the surface's own border edges) left out.
inline int inner_line_runs(const maps::Image8& image, int y, glm::vec3 codes, float tolerance) {
    int first = -1, last = -1;
    for (int x = 0; x < image.width; ++x)
        if (image.at(x, y, 3) > 0) first = first < 0 ? x : first, last = x;
    int runs = 0;
    bool in_run = true;  // a run touching the span's start is the border edge
    for (int x = first; x <= last && first >= 0; ++x) {
        const bool on_line = pixel_near(image, x, y, codes, tolerance);
        if (on_line && !in_run) ++runs;
        in_run = on_line;
    }
    return std::max(runs - (in_run ? 1 : 0), 0);  // a run reaching the span's end is the other border edge
}

}  // namespace relief::test
