// SPDX-License-Identifier: MIT
#pragma once
// The viewer's names for the one pane-layout rule (renderer/pane_layout.h, shared with `relief render`):
// rectangles in framebuffer pixels, y down from the top-left; PaneRenderer converts to GL viewports.
#include "renderer/pane_layout.h"

namespace relief::viewer {

using Rect = renderer::PaneRect;
using renderer::grid_shape;
using renderer::PanePlacement;
using renderer::place_panes;

}  // namespace relief::viewer
