// SPDX-License-Identifier: MIT
#pragma once
// Image comparison: the one implementation behind `relief compare` and the golden-image tests.
#include "maps/image.h"

#include <string>

namespace relief::maps {

struct CompareOptions {
    int pixel_threshold = 0;  ///< a pixel counts as "over" when its largest channel difference exceeds this (8-bit codes)
};

struct CompareResult {
    bool same_size = true;
    int max_difference = 0;       ///< largest per-channel difference over all pixels (8-bit codes, RGB and A)
    double mean_difference = 0;   ///< mean over pixels of the largest channel difference
    double share_over = 0;        ///< share of pixels (0..1) whose difference exceeds the threshold
    size_t pixels_over = 0;
    int worst_x = 0, worst_y = 0; ///< a pixel with the largest difference
};

/// Compares two 8-bit images of equal size and channel count (RGB vs RGBA: alpha taken as 255).
CompareResult compare_images(const Image8& a, const Image8& b, const CompareOptions& options);

/// A heat map of the per-pixel difference: black = equal, through red and yellow to white at `full_scale`.
Image8 difference_heat_map(const Image8& a, const Image8& b, int full_scale = 64);

/// One-line summary: "max 3, mean 0.0123, 0.51% of pixels over 2".
std::string describe(const CompareResult& r, const CompareOptions& options);

}  // namespace relief::maps
