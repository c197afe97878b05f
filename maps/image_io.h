// SPDX-License-Identifier: MIT
#pragma once
// Image files. Loading never trusts the file: a missing, empty, truncated or oversized file throws
// relief::Error naming it. Saving is atomic (temporary file, then rename).
#include "maps/image.h"

#include <string>

namespace relief::maps {

/// Largest accepted width or height; bigger files are rejected before decoding.
inline constexpr int kMaxImageDimension = 16384;

struct LoadedImage {
    ImageF image;       ///< samples in [0,1] as stored in the file (no transfer function applied)
    int bits_per_sample = 8;
};

/// Loads PNG (8/16-bit), JPEG, TGA, BMP. `color_space` tags the result (the caller knows whether the
/// file is a photo or a data map).
LoadedImage load_image(const std::string& path, ColorSpace color_space = ColorSpace::Linear);

/// Saves an 8-bit PNG atomically.
void save_png(const std::string& path, const Image8& image);
/// Saves a 16-bit PNG atomically.
void save_png16(const std::string& path, const Image16& image);

}  // namespace relief::maps
