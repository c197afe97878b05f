// SPDX-License-Identifier: MIT
#pragma once
// A rendered pane (image, surface uvs, cost, error) and the labelled composite of several. GL-free: the panes
// come from renderer/comparison.h's render_panes; composition is CPU work on RGBA8 images.
#include "maps/image.h"
#include "renderer/pane_layout.h"
#include "renderer/pane_metrics.h"
#include "renderer/technique.h"

#include <cstdint>
#include <string>
#include <vector>

namespace relief::renderer {

/// Where a pane's frame time came from.
enum class TimingSource { CpuGlFinish, GpuTimerQuery };
const char* timing_source_name(TimingSource s);  ///< "cpu-glfinish", "gpu-timer-query"

struct Pane {
    std::string technique_id;
    std::string label;        ///< the technique's short name
    std::string params;       ///< ParamValues::to_string()
    maps::Image8 image;       ///< RGBA8, sRGB codes, alpha = coverage
    maps::ImageF surface_uv;  ///< the uv each pixel shows (2 channels), for the position error
    DrawStats stats;
    /// Triangles the GPU really assembled for the image (a GL_PRIMITIVES_GENERATED query around its draw:
    /// after GS amplification and tessellation, before clipping and culling); stats.triangles_drawn is the
    /// declared estimate.
    std::uint64_t primitives_generated = 0;
    TimingSource timing_source = TimingSource::CpuGlFinish;
    double frame_ms = 0;  ///< median over the timed frames
    double frame_p95_ms = 0;
    double cpu_submit_ms = 0;  ///< median CPU time to submit the draw
    std::vector<double> frame_samples_ms;
    PaneError error;
    /// Why this pane cannot be right for this scene (its method's inputs are invalid: "UVs overlap (100%
    /// shared)" for an object-space map on the cube); empty when it can. Such a pane's error is "n/a".
    std::string invalid_reason;
    bool timings_hidden = false;  ///< labels show "--" for times (deterministic renders: byte-stable images)
    /// Measured against the self-shadowed truth (PaneSet::shadowed_truth): the pane has shadows on.
    bool shadowed_reference = false;
};

struct ComposeOptions {
    bool labels = true;
    bool heat_map = false;       ///< draw each pane's error heat map instead of its image
    double wipe_position = 0.5;  ///< wipe: divider position, 0..1 of the width
    /// Heat maps of panes measured against the shadowed truth (Pane::shadowed_reference) compare with this one
    /// (PaneSet::shadowed_truth); null or empty: with `truth`.
    const maps::Image8* shadowed_truth = nullptr;
};

/// The heat map's scale: the error (max |a - b| over RGB, linear) that error_heat_map draws white.
inline constexpr double kHeatMapFullScale = 0.25;

/// Draws the heat map's legend into `img` with its lower right corner at (right, bottom): the colour ramp from
/// 0 to kHeatMapFullScale with its values under it and what it measures above. Returns its width and height.
std::pair<int, int> draw_heat_map_legend(maps::Image8& img, int right, int bottom, int scale);
/// A heat-ramp legend for any measure: `title` above, ticks at 0, full_scale/2 and full_scale+ with `unit`.
struct HeatLegend {
    std::string title{};
    double full_scale = kHeatMapFullScale;
    std::string unit{};  ///< after each tick's number, e.g. " deg"
};
std::pair<int, int> draw_heat_legend(maps::Image8& img, int right, int bottom, int scale, const HeatLegend& legend);

/// Lays the panes out into one RGBA8 image (alpha 255) with labels, on layout_geometry()'s grid. `truth` is
/// needed for heat maps.
maps::Image8 compose_layout(PaneLayout layout, const std::vector<Pane>& panes, const maps::Image8* truth, int width,
                            int height, const ComposeOptions& options);

/// The label lines of a pane ("POM", "12.3 ms cpu-glfinish", "err 0.012 >0.05: 3.4% sil 0.2%", "2.0k tris").
std::vector<std::string> pane_label_lines(const Pane& pane);

}  // namespace relief::renderer
