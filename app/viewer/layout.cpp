// SPDX-License-Identifier: MIT
#include "app/viewer/layout.h"

#include <algorithm>
#include <cmath>

namespace relief::viewer {

void grid_shape(int n, int& columns, int& rows) {
    n = std::max(n, 1);
    columns = int(std::ceil(std::sqrt(double(n))));
    rows = (n + columns - 1) / columns;
}

std::vector<PanePlacement> place_panes(PaneLayout layout, int n, Rect area, float wipe) {
    std::vector<PanePlacement> out;
    if (n <= 0 || area.empty()) return out;
    if (layout == PaneLayout::Single || n == 1) {
        out.push_back({area, area});
        return out;
    }
    if (layout == PaneLayout::Wipe) {
        const int split = area.x + int(std::lround(std::clamp(wipe, 0.0f, 1.0f) * float(area.width)));
        out.push_back({area, {area.x, area.y, split - area.x, area.height}});
        out.push_back({area, {split, area.y, area.x + area.width - split, area.height}});
        return out;
    }
    int columns = 0, rows = 0;
    grid_shape(n, columns, rows);
    constexpr int kGap = 2;
    for (int i = 0; i < n; ++i) {
        const int c = i % columns, r = i / columns;
        const int x0 = area.x + (area.width + kGap) * c / columns;
        const int x1 = area.x + (area.width + kGap) * (c + 1) / columns - kGap;
        const int y0 = area.y + (area.height + kGap) * r / rows;
        const int y1 = area.y + (area.height + kGap) * (r + 1) / rows - kGap;
        const Rect cell{x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0)};
        out.push_back({cell, cell});
    }
    return out;
}

}  // namespace relief::viewer
