// SPDX-License-Identifier: MIT
#include "maps/filters.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace relief::maps {

namespace {
bool has_alpha(const ImageF& img) { return img.channels == 2 || img.channels == 4; }
int color_channels(const ImageF& img) { return has_alpha(img) ? img.channels - 1 : img.channels; }

template <class F>
ImageF map_colour(const ImageF& src, F f) {
    ImageF out = src;
    const int cc = color_channels(src);
    for_rows(src.height, {}, [&](int y0, int y1) {
        for (size_t i = size_t(y0) * size_t(src.width); i < size_t(y1) * size_t(src.width); ++i)
            for (int c = 0; c < cc; ++c) {
                float& v = out.pixels[i * size_t(src.channels) + size_t(c)];
                v = f(v);
            }
    });
    return out;
}
}  // namespace

ImageF grayscale(const ImageF& src, GrayscaleMethod method, const ProgressFn& progress) {
    ImageF out(src.width, src.height, 1);
    const int cc = color_channels(src);
    const bool srgb = src.color_space == ColorSpace::Srgb;
    for_rows(src.height, progress, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < src.width; ++x) {
                const float* p = &src.pixels[src.index(x, y)];
                float v;
                if (cc < 3) {
                    v = srgb && method == GrayscaleMethod::Rec709 ? srgb_to_linear(p[0]) : p[0];
                } else if (method == GrayscaleMethod::Average) {
                    v = (p[0] + p[1] + p[2]) / 3.0f;
                } else {
                    float r = p[0], g = p[1], b = p[2];
                    if (srgb) {
                        r = srgb_to_linear(r);
                        g = srgb_to_linear(g);
                        b = srgb_to_linear(b);
                    }
                    v = 0.2126f * r + 0.7152f * g + 0.0722f * b;
                }
                out.pixels[size_t(y) * size_t(src.width) + size_t(x)] = v;
            }
    });
    return out;
}

static ImageF blur_any_radius(const ImageF& src, float sigma, Edge edge, const ProgressFn& progress);

ImageF gaussian_blur(const ImageF& src, float sigma, Edge edge, const ProgressFn& progress) {
    check_value(blur_radius_param(), sigma, "blur: ");
    return blur_any_radius(src, sigma, edge, progress);
}

// gaussian_blur without the range check of `blur`'s radius: height-from-photo's coarsest band (bands=10,
// a declared value) blurs with sigma 2^9, beyond what the blur operation offers.
static ImageF blur_any_radius(const ImageF& src, float sigma, Edge edge, const ProgressFn& progress) {
    if (sigma == 0 || src.empty()) return src;
    const int r = int(std::ceil(3.0f * sigma));
    std::vector<float> k(size_t(2 * r + 1));
    float sum = 0;
    for (int i = -r; i <= r; ++i) sum += k[size_t(i + r)] = std::exp(-0.5f * float(i * i) / (sigma * sigma));
    for (float& v : k) v /= sum;
    const int w = src.width, h = src.height, ch = src.channels;
    ImageF tmp(w, h, ch), out(w, h, ch, 0.0f, src.color_space);
    tmp.color_space = src.color_space;
    for_rows(h, sub_progress(progress, 0, 0.5f), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < ch; ++c) {
                    float acc = 0;
                    for (int i = -r; i <= r; ++i) acc += k[size_t(i + r)] * src.at(edge_index(x + i, w, edge), y, c);
                    tmp.at(x, y, c) = acc;
                }
    });
    for_rows(h, sub_progress(progress, 0.5f, 1), [&](int y0, int y1) {
        std::vector<float> acc(size_t(w) * size_t(ch));
        for (int y = y0; y < y1; ++y) {
            std::fill(acc.begin(), acc.end(), 0.0f);
            for (int i = -r; i <= r; ++i) {
                const float* row = &tmp.pixels[size_t(edge_index(y + i, h, edge)) * size_t(w) * size_t(ch)];
                const float kv = k[size_t(i + r)];
                for (size_t j = 0; j < acc.size(); ++j) acc[j] += kv * row[j];
            }
            std::copy(acc.begin(), acc.end(), out.pixels.begin() + std::ptrdiff_t(size_t(y) * size_t(w) * size_t(ch)));
        }
    });
    return out;
}

ImageF median_filter(const ImageF& src, int radius, Edge edge, const ProgressFn& progress) {
    check_value(median_radius_param(), radius, "median: ");
    if (radius == 0 || src.empty()) return src;
    ImageF out(src.width, src.height, src.channels, 0.0f, src.color_space);
    const int n = (2 * radius + 1) * (2 * radius + 1);
    for_rows(src.height, progress, [&](int y0, int y1) {
        std::vector<float> window(static_cast<size_t>(n));
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < src.width; ++x)
                for (int c = 0; c < src.channels; ++c) {
                    size_t k = 0;
                    for (int dy = -radius; dy <= radius; ++dy) {
                        const int yy = edge_index(y + dy, src.height, edge);
                        for (int dx = -radius; dx <= radius; ++dx) window[k++] = src.at(edge_index(x + dx, src.width, edge), yy, c);
                    }
                    std::nth_element(window.begin(), window.begin() + n / 2, window.end());
                    out.at(x, y, c) = window[size_t(n / 2)];
                }
    });
    return out;
}

ImageF levels(const ImageF& src, const LevelsOptions& o) {
    if (!(o.in_white > o.in_black)) throw Error("levels: in_white must be greater than in_black");
    if (!(o.gamma > 0)) throw Error("levels: gamma must be positive");
    const float inv_range = 1.0f / (o.in_white - o.in_black), inv_gamma = 1.0f / o.gamma;
    return map_colour(src, [&](float v) {
        const float t = std::clamp((v - o.in_black) * inv_range, 0.0f, 1.0f);
        return o.out_black + (o.out_white - o.out_black) * std::pow(t, inv_gamma);
    });
}

ImageF contrast(const ImageF& src, float amount) {
    return map_colour(src, [&](float v) { return std::clamp((v - 0.5f) * amount + 0.5f, 0.0f, 1.0f); });
}

ImageF invert(const ImageF& src) {
    return map_colour(src, [](float v) { return 1.0f - v; });
}

ImageF normalize(const ImageF& src) {
    ImageF out = src;
    const size_t n = size_t(src.width) * size_t(src.height);
    for (int c = 0; c < src.channels; ++c) {
        float lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < n; ++i) {
            lo = std::min(lo, src.pixels[i * size_t(src.channels) + size_t(c)]);
            hi = std::max(hi, src.pixels[i * size_t(src.channels) + size_t(c)]);
        }
        const float s = hi > lo ? 1.0f / (hi - lo) : 0.0f;
        for (size_t i = 0; i < n; ++i) {
            float& v = out.pixels[i * size_t(src.channels) + size_t(c)];
            v = s > 0 ? (v - lo) * s : 0.5f;
        }
    }
    return out;
}

ImageF height_from_photo(const ImageF& src, const HeightFromPhotoOptions& o, const ProgressFn& progress) {
    if (o.bands < 1 || o.bands > 10) throw Error("height-from-photo: bands is out of range [1, 10]");
    const ImageF gray = src.channels == 1 ? src : grayscale(src, GrayscaleMethod::Rec709);
    ImageF sum(gray.width, gray.height, 1);
    ImageF previous = gray;
    for (int i = 0; i < o.bands; ++i) {
        const ProgressFn part = sub_progress(progress, float(i) / float(o.bands), float(i + 1) / float(o.bands));
        const ImageF blurred = blur_any_radius(gray, std::ldexp(1.0f, i), o.edge, part);
        const float t = o.bands == 1 ? 0.0f : float(i) / float(o.bands - 1);
        const float weight = o.fine_weight > 0 && o.coarse_weight > 0
                                 ? o.fine_weight * std::pow(o.coarse_weight / o.fine_weight, t)
                                 : o.fine_weight + (o.coarse_weight - o.fine_weight) * t;
        // Band i: detail between the previous (finer) level and this one. Each band is scaled by 2^i so a
        // coarse band's small amplitude (a blurred photo varies little) still contributes shape.
        const float scale = weight * std::ldexp(1.0f, i);
        for (size_t k = 0; k < sum.pixels.size(); ++k) sum.pixels[k] += scale * (previous.pixels[k] - blurred.pixels[k]);
        previous = blurred;
    }
    return normalize(sum);
}

}  // namespace relief::maps
