// SPDX-License-Identifier: MIT
#pragma once
// A process-wide cap on the pixels of a loaded image, checked with the dimensions before any decoder runs.
// The default adds nothing to kMaxImageDimension per side. The fuzz targets lower it (fuzz/fuzz_image.cpp):
// a few bytes may rightly declare a large image (a flat JPEG codes a 8x8 block in a bit), and decoding one
// per input would spend the fuzzing time on memory traffic instead of on the parsers' branches.
#include "maps/image_io.h"

#include <cstdint>

namespace relief::maps {

/// The default: every image within kMaxImageDimension per side.
inline constexpr std::uint64_t kDefaultMaxImagePixels = std::uint64_t(kMaxImageDimension) * kMaxImageDimension;

/// Sets the largest accepted width x height (at least 1); thread-safe, for the whole process.
void set_max_image_pixels(std::uint64_t pixels);
/// The current cap (kDefaultMaxImagePixels unless set).
std::uint64_t max_image_pixels();

}  // namespace relief::maps
