// SPDX-License-Identifier: MIT
#pragma once
// Where panes go in the scene area. Rectangles are in framebuffer pixels with y down from the top-left
// (the window's convention); the renderer converts to GL's bottom-left viewports.
#include "app/viewer/settings.h"

#include <vector>

namespace relief::viewer {

struct Rect {
    int x = 0, y = 0, width = 0, height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
    bool contains(float px, float py) const { return px >= float(x) && py >= float(y) && px < float(x + width) && py < float(y + height); }
};

struct PanePlacement {
    Rect render;  ///< the pane's render target covers this rectangle
    Rect visible; ///< the part of it shown (wipe shows a part of each full-size pane)
};

/// Single: one pane over the whole area. Grid: columns = ceil(sqrt(n)), rows to fit, row-major, cells
/// separated by a 2-pixel gap. Wipe: the first two panes both cover the whole area, the first visible left of
/// the divider at `wipe` (0..1), the second right of it; further panes are not shown.
std::vector<PanePlacement> place_panes(PaneLayout layout, int pane_count, Rect area, float wipe);

/// Grid dimensions used by place_panes for n panes.
void grid_shape(int pane_count, int& columns, int& rows);

}  // namespace relief::viewer
