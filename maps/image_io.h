// SPDX-License-Identifier: MIT
#pragma once
// Image files. Loading never trusts the file: a missing, empty, truncated or oversized file throws
// relief::Error naming it. Saving is atomic (temporary file, then rename).
#include "maps/image.h"

#include <string>
#include <utility>
#include <vector>

namespace relief::maps {

/// Largest accepted width or height; bigger files are rejected before decoding.
inline constexpr int kMaxImageDimension = 16384;

struct LoadedImage {
    ImageF image;       ///< samples in [0,1] as stored in the file (no transfer function applied); float files as stored
    int bits_per_sample = 8;  ///< 8, 16, or 32 for float samples (EXR, float TIFF)
    /// SRTM .hgt only: the elevations (metres) that samples 0 and 1 stand for (voids take the lowest).
    double elevation_min = 0, elevation_max = 0;
};

/// Loads PNG (8/16-bit), JPEG, TGA, BMP (stb), TIFF (8/16-bit, 32-bit float; libtiff), OpenEXR (float/half;
/// R,G,B,A or Y or the first channels), SRTM .hgt elevation tiles (big-endian int16, square, any side, e.g.
/// 1201 or 3601; stretched to [0,1]). `color_space` tags the result (the caller knows whether the file is a
/// photo or a data map). Float samples are checked: NaN or Inf is an error naming the file and texel.
LoadedImage load_image(const std::string& path, ColorSpace color_space = ColorSpace::Linear);

/// Text metadata for PNG tEXt chunks (keyword, text), e.g. {"Relief.NormalConvention", "directx"}.
using PngText = std::vector<std::pair<std::string, std::string>>;

/// Saves an 8-bit PNG atomically.
void save_png(const std::string& path, const Image8& image, const PngText& text = {});
/// Saves a 16-bit PNG atomically.
void save_png16(const std::string& path, const Image16& image, const PngText& text = {});
/// Saves a 32-bit float OpenEXR (channels Y, YA, RGB or RGBA; ZIP compression) atomically; `text` becomes
/// string attributes of the header.
void save_exr(const std::string& path, const ImageF& image, const PngText& text = {});

}  // namespace relief::maps
