// SPDX-License-Identifier: MIT
#pragma once
// What the viewer draws over the panes with ImGui's background draw list (viewer_ui.cpp): each pane's label
// (technique, cost, error, scene state) and the wipe divider; recent errors and lasting shader errors.
#include "app/viewer/layout.h"
#include "app/viewer/messages.h"
#include "app/viewer/pane_renderer.h"
#include "app/viewer/settings.h"
#include "app/viewer/viewer_scene.h"

#include <memory>
#include <vector>

namespace relief::viewer {

/// Labels at the panes' visible rectangles; timings as "--" when `deterministic`.
void draw_pane_labels(const ViewerSettings& settings, const PaneRenderer& panes, const ViewerScene& scene,
                      bool deterministic, Rect scene_area);
/// Errors and warnings of the last 8 seconds of `clock_seconds`, and shader errors while they last, at the
/// scene's bottom.
void draw_toasts(const MessageLog& messages, double clock_seconds, const PaneRenderer& panes,
                 const std::vector<std::unique_ptr<TechniquePane>>& techniques, Rect scene_area);

}  // namespace relief::viewer
