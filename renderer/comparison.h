// SPDX-License-Identifier: MIT
#pragma once
// Side-by-side comparison: every chosen technique drawn into its own pane from the same view, each pane timed
// and measured against the ground truth pane, then laid out (grid, wipe, single) with labels drawn in. This
// file is the GL part (drawing, timing, readback); the metrics (pane_metrics.h), the layout rule
// (pane_layout.h) and the composition (pane_compose.h) are GL-free.
//
// Data flow: TechniqueSet (built techniques) + TechniqueScene (mesh, maps, view) + ParamValues per id
//   -> render_panes(): per pane RenderTarget -> draw (timed) -> RGBA8 readback; truth drawn once
//   -> measure_error() per pane vs the truth image -> compose_layout() -> labelled RGBA8 image.
#include "maps/image.h"
#include "renderer/pane_compose.h"
#include "renderer/render_target.h"
#include "renderer/technique.h"
#include "renderer/technique_scene.h"

#include <glm/vec3.hpp>

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace relief::renderer {

/// Built techniques by id (programs compiled once).
class TechniqueSet {
public:
    /// Makes and builds `ids` plus the ground truth. Throws for an unknown id or a shader error.
    TechniqueSet(const ShaderLibrary& shaders, const std::vector<std::string>& ids);
    Technique& get(const std::string& id);
    const std::string& truth_id() const { return truth_id_; }

private:
    std::map<std::string, std::unique_ptr<Technique>> techniques_;
    std::string truth_id_;
};

// ---------------------------------------------------------------------------------------------------------
// Timing

/// GPU time of a draw from GL_TIME_ELAPSED queries in a ring: begin()/end() around the draw, results read
/// later without stalling (poll); drain() waits for the outstanding ones (end of a benchmark or a one-off
/// render).
class GpuTimerRing {
public:
    explicit GpuTimerRing(int size = 4);
    void begin();
    void end();
    /// Collects every finished query's time (ms) into `out`; never waits.
    void poll(std::vector<double>& out);
    /// Waits for all outstanding queries and collects them.
    void drain(std::vector<double>& out);

private:
    std::vector<gl::Query> queries_;
    std::vector<bool> pending_;
    int next_ = 0;
};

/// Times one pane's draws: on drivers whose timer queries are not trustworthy (llvmpipe) glFinish before and
/// after and the steady clock; otherwise a GpuTimerRing. CPU submit time (steady clock around the draw, no
/// finish) is measured either way.
class PaneTimer {
public:
    explicit PaneTimer(bool timer_queries_trustworthy);
    TimingSource source() const { return source_; }
    void begin();
    void end();
    /// Frame times (ms) collected so far; `wait` drains outstanding GPU queries.
    std::vector<double> frame_times(bool wait);
    const std::vector<double>& cpu_times() const { return cpu_ms_; }

private:
    TimingSource source_;
    std::unique_ptr<GpuTimerRing> ring_;
    std::vector<double> frame_ms_, cpu_ms_;
    std::chrono::steady_clock::time_point start_;
};

// ---------------------------------------------------------------------------------------------------------
// Panes and layouts

/// Why `info`'s method cannot be right on `scene` (see Pane::invalid_reason), or nothing. Object-space normal
/// maps need UVs that cover the mesh once (mesh/uv_coverage.h).
std::optional<std::string> pane_input_problem(const TechniqueInfo& info, const TechniqueSceneData& scene);

/// The colour (sRGB) of a pane's triangles drawn as lines (PaneRenderOptions::wire_color, `render --wireframe`).
inline constexpr glm::vec3 kPaneWireColor{0.95f, 0.85f, 0.25f};

struct PaneRenderOptions {
    int width = 256, height = 256;  ///< each pane's size
    int warmup_frames = 0;          ///< untimed draws first (shader/pipeline warm-up)
    int timed_frames = 1;           ///< 0: none, each pane drawn once for its picture (no frame times)
    double error_threshold = 0.05;  ///< linear units, for PaneError::share_over
    /// Alpha > 0: each pane's image (Pane::image) gets the triangles its technique drew as lines of this sRGB
    /// colour over it (DrawInputs::wire_color: the generated, displaced ones where it makes them). The errors are
    /// measured on the picture without the lines, so they equal those of a run without them; the truth images
    /// (PaneSet::truth, shadowed_truth) have none.
    glm::vec4 wire_color{0.0f};
};

struct PaneSet {
    std::vector<Pane> panes;  ///< in the order of `ids`
    maps::Image8 truth;       ///< the ground-truth pane's image (empty when no technique is the ground truth)
    maps::ImageF truth_uv;    ///< its surface uvs
    /// The truth with self-shadowing, drawn when a pane has shadows on (Pane::shadowed_reference); else empty.
    maps::Image8 shadowed_truth;
    maps::ImageF shadowed_truth_uv;
};

/// Renders each of `ids` (and the ground truth, for the errors) into its own pane. Warm-up and timed frames go
/// round-robin over the techniques (frame f of all before frame f + 1), then each pane is drawn once more for
/// its image. Needs a current context;
/// leaves the default framebuffer bound.
PaneSet render_panes(TechniqueSet& techniques, const TechniqueScene& scene,
                               const std::map<std::string, ParamValues>& values, const std::vector<std::string>& ids,
                               const PaneRenderOptions& options);

/// One pane to draw: a technique with its values in a scene. Variant panes (renderer/variant_panes.h) repeat a
/// technique with other values, or draw it in a scene made with other scene parameters.
struct PaneJob {
    Technique* technique = nullptr;
    const TechniqueScene* scene = nullptr;
    ParamValues values;
    std::string label;  ///< the pane's label (its first line)
};

/// render_panes for any list of jobs, timed round-robin the same way; `truth` is the reference every other
/// pane's error is measured against (a job equal to it supplies its image). Needs a current context.
PaneSet render_pane_jobs(const std::vector<PaneJob>& jobs, const PaneJob& truth, const PaneRenderOptions& options);

/// Draws one technique into the bound framebuffer region after clearing it (background, alpha 0). With
/// `primitives_generated`, counts what the GPU assembled (GL_PRIMITIVES_GENERATED; waits for the result, so
/// not for timed frames).
DrawStats draw_pane(Technique& technique, const TechniqueScene& scene, const ParamValues& values, int width, int height,
                    std::uint64_t* primitives_generated = nullptr);

}  // namespace relief::renderer
