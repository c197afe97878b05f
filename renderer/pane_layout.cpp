// SPDX-License-Identifier: MIT
#include "renderer/pane_layout.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>

namespace relief::renderer {

PaneLayout parse_pane_layout(const std::string& name) {
    if (name == "single") return PaneLayout::Single;
    if (name == "grid") return PaneLayout::Grid;
    if (name == "wipe") return PaneLayout::Wipe;
    throw Error("layout: unknown layout '" + name + "' (valid: single, grid, wipe)");
}

const char* pane_layout_name(PaneLayout layout) {
    switch (layout) {
        case PaneLayout::Single: return "single";
        case PaneLayout::Grid: return "grid";
        case PaneLayout::Wipe: return "wipe";
    }
    return "grid";
}

GridShape grid_shape(int count, int width, int height) {
    GridShape g;
    count = std::max(count, 1);
    width = std::max(width, 1), height = std::max(height, 1);
    double best = 1e300;
    for (int c = 1; c <= count; ++c) {
        const int r = (count + c - 1) / c;
        const double aspect = (double(width) / c) / (double(height) / r);
        const double score = std::abs(std::log(aspect / 1.1)) + 0.35 * double(c * r - count);
        if (score < best) best = score, g.columns = c, g.rows = r;
    }
    return g;
}

std::vector<PanePlacement> place_panes(PaneLayout layout, int n, PaneRect area, float wipe, int gap) {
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
    const GridShape g = grid_shape(n, area.width, area.height);
    for (int i = 0; i < n; ++i) {
        const int c = i % g.columns, r = i / g.columns;
        const int x0 = area.x + (area.width + gap) * c / g.columns;
        const int x1 = area.x + (area.width + gap) * (c + 1) / g.columns - gap;
        const int y0 = area.y + (area.height + gap) * r / g.rows;
        const int y1 = area.y + (area.height + gap) * (r + 1) / g.rows - gap;
        const PaneRect cell{x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0)};
        out.push_back({cell, cell});
    }
    return out;
}

LayoutGeometry layout_geometry(PaneLayout layout, int count, int width, int height) {
    LayoutGeometry g;
    if (layout != PaneLayout::Grid || count <= 1) {
        g.pane_width = width, g.pane_height = height;
        return g;
    }
    const GridShape shape = grid_shape(count, width, height);
    g.columns = shape.columns, g.rows = shape.rows;
    g.pane_width = width / g.columns;
    g.pane_height = height / g.rows;
    return g;
}

}  // namespace relief::renderer
