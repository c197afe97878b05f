// SPDX-License-Identifier: MIT
#pragma once
// Where panes go: the one layout rule shared by `relief render`/`relief bench` (renderer/pane_compose.h) and the
// viewer (app/viewer). GL-free: plain arithmetic on rectangles, y down from the top-left (the window's and the
// images' convention); the renderer converts to GL's bottom-left viewports where it draws.
#include <string>
#include <vector>

namespace relief::renderer {

enum class PaneLayout { Single, Grid, Wipe };
/// "single", "grid", "wipe"; throws core Error "layout: unknown layout 'x' (valid: single, grid, wipe)".
PaneLayout parse_pane_layout(const std::string& name);
const char* pane_layout_name(PaneLayout layout);

/// Columns and rows of a grid of `count` panes in a width x height area: the shape whose cells come closest
/// to a 1.1:1 aspect, with a penalty per empty cell (a wide window gets 4x2 for eight panes, not 3x3).
struct GridShape {
    int columns = 1, rows = 1;
};
GridShape grid_shape(int count, int width, int height);

struct PaneRect {
    int x = 0, y = 0, width = 0, height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
    bool contains(float px, float py) const {
        return px >= float(x) && py >= float(y) && px < float(x + width) && py < float(y + height);
    }
};

struct PanePlacement {
    PaneRect render;   ///< the pane's render target covers this rectangle
    PaneRect visible;  ///< the part of it shown (wipe shows a part of each full-size pane)
};

/// Single: one pane over the whole area. Grid: grid_shape(), row-major, cells separated by `gap` pixels.
/// Wipe: the first two panes both cover the whole area, the first visible left of the divider at `wipe`
/// (0..1), the second right of it; further panes are not shown. Nothing for an empty area.
std::vector<PanePlacement> place_panes(PaneLayout layout, int count, PaneRect area, float wipe, int gap = 2);

/// Equal-sized panes for an image of width x height (the CLI renders every pane at one size): the grid of
/// grid_shape() with pane = image / grid, or one full-size pane for single and wipe.
struct LayoutGeometry {
    int columns = 1, rows = 1;
    int pane_width = 0, pane_height = 0;
};
LayoutGeometry layout_geometry(PaneLayout layout, int count, int width, int height);

}  // namespace relief::renderer
