// SPDX-License-Identifier: MIT
#pragma once
// The viewer's panes on screen: one render target, timer and measured cost per shown technique, drawn each frame
// from what the viewer shows (PaneFrame: the technique scene, the values each pane draws with, the map slots,
// the mesh) — a technique draw, or the viewer's own debug view / plain shading, overlays (wireframe, normal,
// tangent, bitangent lines), the optional error heat map against the ground truth — and blitted into the
// output framebuffer at the layout's rectangles. Owns the viewer's own programs (debug views, lines, wireframe,
// fallback shading), hot-reloaded with the techniques.
#include "app/viewer/basis_angle_pane.h"
#include "app/viewer/frame_stats.h"
#include "app/viewer/hot_program.h"
#include "app/viewer/layout.h"
#include "app/viewer/map_textures.h"
#include "app/viewer/messages.h"
#include "app/viewer/pane_source.h"
#include "app/viewer/settings.h"
#include "app/viewer/viewer_scene.h"
#include "renderer/comparison.h"
#include "renderer/gpu_mesh.h"
#include "renderer/render_target.h"
#include "renderer/scene.h"
#include "renderer/technique_scene.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace relief::viewer {

/// The wireframe overlay's colour (sRGB), for the base mesh and for the triangles a technique generated: the one
/// `relief render --wireframe` draws with.
inline constexpr glm::vec3 kWireframeColor = renderer::kPaneWireColor;

/// One shown pane.
struct Pane {
    TechniquePane* source = nullptr;
    /// Its values in PaneFrame::drawn_values: the technique id, "id#2", "id#3" for the copies of a technique.
    std::string values_key;
    /// "": it draws in the base scene; else the text of its own scene values (ShownPane::scene_key).
    std::string scene_key;
    std::string drawn_key() const { return ShownPane::pane_drawn_key(values_key, scene_key); }
    std::string label;  ///< the technique's short name and the parameters that differ from the defaults
    renderer::RenderTarget target;
    std::unique_ptr<renderer::PaneTimer> timer;
    SmoothedCost cost;
    renderer::TimingSource timing_source = renderer::TimingSource::CpuGlFinish;
    std::uint64_t triangles = 0;
    /// Technique::triangles_estimate of its last draw (0: not known): the truth is made at least this fine.
    std::uint64_t triangles_estimate = 0;
    /// GL_PRIMITIVES_GENERATED of the pane's last counted draw (0 until a result is in), read without waiting.
    std::uint64_t primitives_generated = 0;
    renderer::gl::Query primitives_query;
    bool primitives_pending = false;
    renderer::PaneError error;
    bool error_against_shadowed_truth = false;  ///< measured against the self-shadowed truth (its shadows are on)
};

/// What one frame's panes are drawn from: the viewer's state, by reference (valid for the call).
struct PaneFrame {
    const ViewerSettings& settings;                          ///< layout, wipe, debug view, overlays, heat map
    renderer::TechniqueScene* scene;                         ///< null: a mesh without UVs (plain shading)
    /// The scene of a Pane::scene_key that is not empty (null while it is made).
    std::function<renderer::TechniqueScene*(const std::string& scene_key)> scene_for;
    const std::map<std::string, ParamValues>& drawn_values;  ///< per Pane::drawn_key(): the values it draws with
    bool scene_ready;  ///< a scene preparation ended once (before: nothing is drawn)
    bool scene_preparing;
    const renderer::GpuMesh& mesh;
    std::size_t mesh_triangles;
    glm::vec2 mesh_y_range;  ///< the RecolorFromY debug view's range
    float scene_radius;
    const SceneMap& height;
    const SceneMap& normal;
    const SceneMap& albedo;
    TechniquePane* truth;  ///< the ground truth (heat map); may be null
    MessageLog& messages;
    /// Scripted, byte-stable frames: the primitives count is waited for (else read when available, late).
    bool deterministic = false;
};

class PaneRenderer {
public:
    PaneRenderer(const renderer::ShaderLibrary& library, bool timer_queries_trustworthy);

    /// Shows these techniques (in order): a fresh target and timer each.
    void set_panes(const std::vector<TechniquePane*>& sources);
    std::vector<Pane>& panes() { return panes_; }
    const std::vector<Pane>& panes() const { return panes_; }
    bool timer_queries_trustworthy() const { return timer_queries_trustworthy_; }

    /// Draws every pane into its target and blits the visible parts into `framebuffer` (width x height, the
    /// window's pixels, y down in `scene_area`). Writes `view` into the scene first: every technique reads the
    /// camera and light from there. Returns true when every pane drew its technique with its current values.
    bool render(GLuint framebuffer, int width, int height, Rect scene_area, const renderer::SceneView& view,
                const PaneFrame& frame);
    /// Triangles drawn by the last render(), over all panes.
    std::size_t last_triangles() const { return last_triangles_; }
    /// The viewer's own programs (debug views, lines, wireframe, fallback): reloaded and reported with the techniques.
    std::vector<HotProgram*> own_programs();
    std::vector<const HotProgram*> own_programs() const;

private:
    static renderer::TechniqueScene* scene_of(const Pane& pane, const PaneFrame& frame);
    void render_pane(Pane& pane, const Rect& rect, const renderer::SceneView& view, const PaneFrame& frame);
    void apply_heat_map(Pane& pane, const Rect& rect, const PaneFrame& frame);
    void bind_own_uniforms(const renderer::SceneView& view, int width, int height, const PaneFrame& frame);
    void draw_debug_view(const PaneFrame& frame);
    /// Normals, tangents, bitangents; the base mesh's wireframe too when `base_wireframe` (panes that are not a
    /// technique's: technique panes draw their own generated triangles, TechniquePane::draw_wireframe).
    void draw_overlays(const PaneFrame& frame, bool base_wireframe);

    bool timer_queries_trustworthy_ = false;
    std::vector<Pane> panes_;
    std::vector<HotProgram> debug_programs_;  // indexed by DebugView - 1
    HotProgram lines_program_, solid_program_, fallback_program_;
    BasisAnglePane basis_angle_;  ///< DebugView::BasisAngle: its own program and target
    renderer::RenderTarget truth_target_;
    renderer::SceneUniforms uniforms_;
    std::size_t last_triangles_ = 0;
};

/// F5 and the Reload button: rebuilds every technique that was built (or failed) and the panes' own built
/// programs; errors become messages.
void reload_all_programs(const std::vector<std::unique_ptr<TechniquePane>>& techniques, PaneRenderer& panes,
                         MessageLog& messages);
/// Hot reload: rebuilds each program whose shader files changed on disk, with a message per reload or new error.
void reload_changed_programs(const std::vector<std::unique_ptr<TechniquePane>>& techniques, PaneRenderer& panes,
                             MessageLog& messages);

}  // namespace relief::viewer
