// SPDX-License-Identifier: MIT
#pragma once
// Text drawn on the CPU into an RGBA8 image (headless labels): stb_easy_font's segment font, scaled.
#include "maps/image.h"

#include <array>
#include <cstdint>
#include <string>

namespace relief::renderer {

using Rgba8 = std::array<std::uint8_t, 4>;

/// Width and height in pixels of `text` (may hold '\n') at `scale`.
std::pair<int, int> measure_text(const std::string& text, int scale);
/// Draws `text` with its top-left corner at (x, y) (image pixels, y down). Clipped to the image.
void draw_text(maps::Image8& image, int x, int y, const std::string& text, Rgba8 color, int scale = 1);
/// Blends a filled rectangle with `color` (alpha = opacity) into the image. Clipped.
void fill_rect(maps::Image8& image, int x, int y, int width, int height, Rgba8 color);

/// A count for labels: "512", "8.2k", "2.10M".
std::string count_text(std::uint64_t n);

}  // namespace relief::renderer
