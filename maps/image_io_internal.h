// SPDX-License-Identifier: MIT
#pragma once
// Shared by the image_io*.cpp files only (not part of maps/' interface).
#include "maps/image_io.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace relief::maps::detail {

/// Throws file_error unless 0 < w, h <= kMaxImageDimension and w * h <= max_image_pixels() (image_limits.h).
void check_dimensions(const std::string& path, long long w, long long h);

/// Decodes a PNG held in memory with libpng (any bit depth, palette, grey, alpha, interlace); 16-bit files
/// keep their 16 bits. Text chunks (tEXt, zTXt, iTXt) go to LoadedImage::text.
LoadedImage decode_png(const std::string& path, const std::uint8_t* data, std::size_t size);

}  // namespace relief::maps::detail
