// SPDX-License-Identifier: MIT
#include "renderer/text_overlay.h"

#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace relief::renderer {

void fill_rect(maps::Image8& image, int x, int y, int width, int height, Rgba8 color) {
    const int x0 = std::max(0, x), y0 = std::max(0, y);
    const int x1 = std::min(image.width, x + width), y1 = std::min(image.height, y + height);
    const float a = float(color[3]) / 255.0f;
    for (int py = y0; py < y1; ++py)
        for (int px = x0; px < x1; ++px)
            for (int c = 0; c < 3 && c < image.channels; ++c) {
                std::uint8_t& d = image.at(px, py, c);
                d = std::uint8_t(std::lround(float(d) * (1.0f - a) + float(color[size_t(c)]) * a));
            }
}

std::pair<int, int> measure_text(const std::string& text, int scale) {
    std::vector<char> buf(text.begin(), text.end());
    buf.push_back('\0');
    return {stb_easy_font_width(buf.data()) * scale, stb_easy_font_height(buf.data()) * scale};
}

void draw_text(maps::Image8& image, int x, int y, const std::string& text, Rgba8 color, int scale) {
    std::vector<char> buf(text.begin(), text.end());
    buf.push_back('\0');
    std::vector<char> vertices(std::max<size_t>(4096, text.size() * 270 * 4));  // ~270 bytes per character
    const int quads = stb_easy_font_print(0.0f, 0.0f, buf.data(), nullptr, vertices.data(), int(vertices.size()));
    struct V {
        float x, y, z;
        unsigned char c[4];
    };
    const V* v = reinterpret_cast<const V*>(vertices.data());
    for (int q = 0; q < quads; ++q) {
        const V* quad = v + q * 4;
        const float qx0 = std::min({quad[0].x, quad[1].x, quad[2].x, quad[3].x});
        const float qy0 = std::min({quad[0].y, quad[1].y, quad[2].y, quad[3].y});
        const float qx1 = std::max({quad[0].x, quad[1].x, quad[2].x, quad[3].x});
        const float qy1 = std::max({quad[0].y, quad[1].y, quad[2].y, quad[3].y});
        fill_rect(image, x + int(qx0) * scale, y + int(qy0) * scale, int(qx1 - qx0) * scale, int(qy1 - qy0) * scale,
                  {color[0], color[1], color[2], 255});
    }
}

std::string count_text(std::uint64_t n) {
    char buf[32];
    if (n >= 1000000) std::snprintf(buf, sizeof buf, "%.2fM", double(n) / 1e6);
    else if (n >= 1000) std::snprintf(buf, sizeof buf, "%.1fk", double(n) / 1e3);
    else std::snprintf(buf, sizeof buf, "%llu", static_cast<unsigned long long>(n));
    return buf;
}

}  // namespace relief::renderer
