// SPDX-License-Identifier: MIT
#pragma once
// CPU images: 1-4 interleaved channels of float, 8-bit or 16-bit samples, rows top to bottom.
// No GL here: the renderer uploads what maps/ makes.
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace relief::maps {

/// How the samples should be interpreted. Colour maps (photos, albedo) are sRGB-encoded; data maps
/// (height, normal, AO) are linear and must never go through an sRGB conversion.
enum class ColorSpace { Linear, Srgb };

template <class T>
struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;
    ColorSpace color_space = ColorSpace::Linear;
    std::vector<T> pixels;  ///< width*height*channels samples, interleaved

    Image() = default;
    Image(int w, int h, int c, T fill = T{}, ColorSpace cs = ColorSpace::Linear)
        : width(w), height(h), channels(c), color_space(cs), pixels(size_t(w) * size_t(h) * size_t(c), fill) {}

    bool empty() const { return pixels.empty(); }
    size_t sample_count() const { return pixels.size(); }
    size_t index(int x, int y, int c = 0) const {
        assert(x >= 0 && x < width && y >= 0 && y < height && c >= 0 && c < channels);
        return (size_t(y) * size_t(width) + size_t(x)) * size_t(channels) + size_t(c);
    }
    T& at(int x, int y, int c = 0) { return pixels[index(x, y, c)]; }
    const T& at(int x, int y, int c = 0) const { return pixels[index(x, y, c)]; }
};

using ImageF = Image<float>;
using Image8 = Image<std::uint8_t>;
using Image16 = Image<std::uint16_t>;

/// Converts [0,1] floats to 8-bit codes by rounding (v*255 + 0.5), clamping out-of-range values.
Image8 to_8bit(const ImageF& src);
/// Converts [0,1] floats to 16-bit codes by rounding, clamping.
Image16 to_16bit(const ImageF& src);
ImageF to_float(const Image8& src);
ImageF to_float(const Image16& src);

/// sRGB transfer functions (IEC 61966-2-1).
float srgb_to_linear(float v);
float linear_to_srgb(float v);

}  // namespace relief::maps
