// SPDX-License-Identifier: MIT
#include "maps/image.h"

#include <algorithm>
#include <cmath>

namespace relief::maps {

namespace {
template <class Out, class In, class F>
Image<Out> convert(const Image<In>& src, F f) {
    Image<Out> out;
    out.width = src.width;
    out.height = src.height;
    out.channels = src.channels;
    out.color_space = src.color_space;
    out.pixels.resize(src.pixels.size());
    std::transform(src.pixels.begin(), src.pixels.end(), out.pixels.begin(), f);
    return out;
}
}  // namespace

Image8 to_8bit(const ImageF& src) {
    return convert<std::uint8_t>(src, [](float v) {
        return std::uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
    });
}
Image16 to_16bit(const ImageF& src) {
    return convert<std::uint16_t>(src, [](float v) {
        return std::uint16_t(std::clamp(v, 0.0f, 1.0f) * 65535.0f + 0.5f);
    });
}
ImageF to_float(const Image8& src) {
    return convert<float>(src, [](std::uint8_t v) { return float(v) / 255.0f; });
}
ImageF to_float(const Image16& src) {
    return convert<float>(src, [](std::uint16_t v) { return float(v) / 65535.0f; });
}

float srgb_to_linear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}
float linear_to_srgb(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

}  // namespace relief::maps
