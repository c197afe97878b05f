// SPDX-License-Identifier: MIT
#include "maps/image_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace relief::maps {

namespace {
int sample(const Image8& img, int x, int y, int c) {
    if (c < img.channels) return img.at(x, y, c);
    if (c == 3) return 255;  // missing alpha is opaque
    return img.at(x, y, 0);  // gray images: replicate
}
int pixel_difference(const Image8& a, const Image8& b, int x, int y) {
    int d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(sample(a, x, y, c) - sample(b, x, y, c)));
    return d;
}
}  // namespace

CompareResult compare_images(const Image8& a, const Image8& b, const CompareOptions& options) {
    CompareResult r;
    if (a.width != b.width || a.height != b.height) {
        r.same_size = false;
        r.max_difference = 255;
        r.mean_difference = 255;
        r.share_over = 1.0;
        return r;
    }
    double sum = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const int d = pixel_difference(a, b, x, y);
            sum += d;
            if (d > r.max_difference) {
                r.max_difference = d;
                r.worst_x = x;
                r.worst_y = y;
            }
            if (d > options.pixel_threshold) ++r.pixels_over;
        }
    }
    const double n = double(a.width) * double(a.height);
    r.mean_difference = n > 0 ? sum / n : 0.0;
    r.share_over = n > 0 ? double(r.pixels_over) / n : 0.0;
    return r;
}

Image8 difference_heat_map(const Image8& a, const Image8& b, int full_scale) {
    const int w = std::min(a.width, b.width), h = std::min(a.height, b.height);
    Image8 out(w, h, 3);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const float t = std::min(1.0f, float(pixel_difference(a, b, x, y)) / float(std::max(full_scale, 1)));
            // black → red → yellow → white
            out.at(x, y, 0) = std::uint8_t(255.0f * std::min(1.0f, 3.0f * t));
            out.at(x, y, 1) = std::uint8_t(255.0f * std::clamp(3.0f * t - 1.0f, 0.0f, 1.0f));
            out.at(x, y, 2) = std::uint8_t(255.0f * std::clamp(3.0f * t - 2.0f, 0.0f, 1.0f));
        }
    }
    return out;
}

std::string describe(const CompareResult& r, const CompareOptions& options) {
    if (!r.same_size) return "images differ in size";
    char buf[200];
    std::snprintf(buf, sizeof buf, "max %d (at %d,%d), mean %.4f, %.3f%% of pixels over %d", r.max_difference, r.worst_x,
                  r.worst_y, r.mean_difference, 100.0 * r.share_over, options.pixel_threshold);
    return buf;
}

}  // namespace relief::maps
