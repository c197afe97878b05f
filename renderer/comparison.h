// SPDX-License-Identifier: MIT
#pragma once
// Side-by-side comparison: every chosen technique drawn into its own pane from the same view, each pane timed
// and measured against the ground truth pane, then laid out (grid, wipe, single) with labels drawn in.
//
// Data flow: TechniqueSet (built techniques) + TechniqueScene (mesh, maps, view) + ParamValues per id
//   -> render_panes(): per pane RenderTarget -> draw (timed) -> RGBA8 readback; truth drawn once
//   -> measure_error() per pane vs the truth image -> compose_layout() -> labelled RGBA8 image.
#include "maps/image.h"
#include "renderer/render_target.h"
#include "renderer/technique.h"
#include "renderer/technique_scene.h"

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

/// Where a pane's frame time came from.
enum class TimingSource { CpuGlFinish, GpuTimerQuery };
const char* timing_source_name(TimingSource s);  ///< "cpu-glfinish", "gpu-timer-query"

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
// Error

/// A pane against the truth, by kind of error (docs/ARCHITECTURE.md, "What each error measures"):
/// - image: mean_abs_linear / share_over, every pixel either covers (what the eye sees; punishes detail in the
///   wrong place twice, so bump and normal mapping barely beat Phong on it);
/// - silhouette: silhouette_mismatch, the share of those pixels covered by exactly one (favours methods that
///   change the outline: displacement, POM with silhouettes; bump, normal mapping and Phong keep the base
///   mesh's outline);
/// - position: uv_error_texels, where both cover, how far (in height-map texels) the surface point the pane
///   shows is from the one the truth shows (parallax, POM, displacement move it; bump/normal/Phong do not);
/// - shading: shading_error, mean |a - b| where both cover (lighting and normals alone, no coverage).
struct PaneError {
    bool measured = false;         ///< false for the truth pane itself and for panes whose inputs are invalid
    double mean_abs_linear = 0;    ///< mean |a - b| over RGB in linear [0,1], over pixels covered by either
    double share_over = 0;         ///< share (0..1) of those pixels whose largest channel error exceeds the threshold
    double silhouette_mismatch = 0;///< share (0..1) of those pixels covered by exactly one of the two
    double shading_error = 0;      ///< mean |a - b| (linear RGB) over pixels covered by both
    bool uv_measured = false;      ///< both panes had a surface-uv target
    double uv_error_texels = 0;    ///< mean distance in texels between the uv shown and the truth's, where both cover
    size_t pixels_compared = 0;
    size_t pixels_both = 0;        ///< covered by both
};

/// Coverage comes from alpha (panes clear to alpha 0 and every technique writes alpha 1). `threshold` in
/// linear units.
PaneError measure_error(const maps::Image8& pane, const maps::Image8& truth, double threshold);
/// Adds the position error: `pane_uv` / `truth_uv` are the surface uvs each pixel shows (2 channels, from
/// RenderTarget::read_surface_uv), `texels_per_uv` the height map's texels per uv unit. Differences are taken
/// modulo whole tiles (the maps repeat), so a seam between u = 0 and u = 4 is no error.
void measure_uv_error(PaneError& error, const maps::Image8& pane, const maps::Image8& truth, const maps::ImageF& pane_uv,
                      const maps::ImageF& truth_uv, glm::vec2 texels_per_uv);
/// Per-pixel error as a heat map (black 0, red, yellow, white at `full_scale` linear error); uncovered-by-both
/// pixels stay background. Alpha 255 where either image covers.
maps::Image8 error_heat_map(const maps::Image8& pane, const maps::Image8& truth, double full_scale = 0.25);

// ---------------------------------------------------------------------------------------------------------
// Panes and layouts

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
    double frame_ms = 0;      ///< median over the timed frames
    double frame_p95_ms = 0;
    double cpu_submit_ms = 0; ///< median CPU time to submit the draw
    std::vector<double> frame_samples_ms;
    PaneError error;
    /// Why this pane cannot be right for this scene (its method's inputs are invalid: "UVs overlap (100%
    /// shared)" for an object-space map on the cube); empty when it can. Such a pane's error is "n/a".
    std::string invalid_reason;
    bool timings_hidden = false;  ///< labels show "--" for times (deterministic renders: byte-stable images)
};

/// Why `info`'s method cannot be right on `scene` (see Pane::invalid_reason), or nothing. Object-space normal
/// maps need UVs that cover the mesh once (mesh/uv_coverage.h).
std::optional<std::string> pane_input_problem(const TechniqueInfo& info, const TechniqueSceneData& scene);

struct PaneRenderOptions {
    int width = 256, height = 256;  ///< each pane's size
    int warmup_frames = 0;          ///< untimed draws first (shader/pipeline warm-up)
    int timed_frames = 1;
    double error_threshold = 0.05;  ///< linear units, for PaneError::share_over
};

struct PaneSet {
    std::vector<Pane> panes;  ///< in the order of `ids`
    maps::Image8 truth;       ///< the ground-truth pane's image (empty when no technique is the ground truth)
    maps::ImageF truth_uv;    ///< its surface uvs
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

enum class Layout { Grid, Wipe, Single };
Layout parse_layout(const std::string& name);  ///< "grid", "wipe", "single"; throws listing them

/// The pane size each layout gives `count` panes in a width x height image, and the grid's columns.
struct LayoutGeometry {
    int columns = 1, rows = 1;
    int pane_width = 0, pane_height = 0;
};
LayoutGeometry layout_geometry(Layout layout, int count, int width, int height);

struct ComposeOptions {
    bool labels = true;
    bool heat_map = false;      ///< draw each pane's error heat map instead of its image
    double wipe_position = 0.5; ///< wipe: divider position, 0..1 of the width
};

/// Lays the panes out into one RGBA8 image (alpha 255) with labels. `truth` is needed for heat maps.
maps::Image8 compose_layout(Layout layout, const std::vector<Pane>& panes, const maps::Image8* truth, int width,
                            int height, const ComposeOptions& options);

/// The label lines of a pane ("POM", "12.3 ms cpu-glfinish", "err 0.012 >0.05: 3.4% sil 0.2%", "2.0k tris").
std::vector<std::string> pane_label_lines(const Pane& pane);

}  // namespace relief::renderer
