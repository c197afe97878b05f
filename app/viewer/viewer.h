// SPDX-License-Identifier: MIT
#pragma once
// The viewer itself, independent of any window: the state the panes show (mesh, map slots, technique scene,
// parameter values, cameras), input handling, and one frame, wiring its parts: SidePanel and BakePanel (the
// ImGui panels), SceneJobs (model, scene and pane-mesh background jobs), PaneRenderer (the panes), MessageLog.
// The host (window_loop.cpp for GLFW under X, headless_host.cpp for tests into an
// FBO) owns the GL context and the ImGui backends, and calls frame() between ImGui::NewFrame() and
// ImGui::Render().
#include "app/viewer/background_job.h"
#include "app/viewer/bake_panel.h"
#include "app/viewer/cameras.h"
#include "app/viewer/frame_input.h"
#include "app/viewer/frame_stats.h"
#include "app/viewer/hot_program.h"
#include "app/viewer/inspector_panel.h"
#include "app/viewer/layout.h"
#include "app/viewer/map_generator.h"
#include "app/viewer/map_slots.h"
#include "app/viewer/messages.h"
#include "app/viewer/pane_renderer.h"
#include "app/viewer/pane_source.h"
#include "app/viewer/scene_jobs.h"
#include "app/viewer/settings.h"
#include "app/viewer/side_panel.h"
#include "app/viewer/view_cameras.h"
#include "app/viewer/viewer_scene.h"
#include "mesh/mesh_io.h"
#include "renderer/comparison.h"
#include "renderer/gpu_mesh.h"
#include "renderer/render_target.h"
#include "renderer/renderdoc_capture.h"
#include "renderer/scene.h"
#include "renderer/technique_scene.h"

#include <map>

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace relief::viewer {

struct ViewerOptions {
    std::string settings_path;    ///< where settings are read and written; empty = neither
    std::optional<std::string> mesh;  ///< a built-in mesh name or a model path (overrides settings)
    std::optional<std::string> height_map, normal_map, albedo_map;
    /// --techniques and --pane: "ID" or "ID:KEY=VALUE,..." (renderer/variant_panes.h), in order; a technique may
    /// appear more than once, each pane with its own values; a scene key (`height_bits=8`, `scene.KEY=V`) gives
    /// the pane a scene of its own (overrides settings)
    std::vector<std::string> panes;
    std::optional<PaneLayout> layout;
    std::vector<std::string> parameter_overrides;  ///< "technique.key=value" or "scene.key=value", as --set
    std::optional<std::string> bake_high;  ///< the Bake panel's high-poly model path (--bake-high)
    /// --view YAW,PITCH[,DISTANCE]: the orbit camera's angles for the first mesh (its distance fitted to the
    /// panes when absent), as `relief render --view` takes them.
    using InitialView = ViewCameras::InitialView;
    std::optional<InitialView> view;
    bool orthographic = false;              ///< --ortho (overrides settings)
    std::optional<glm::vec2> light;         ///< --light AZIMUTH,ELEVATION in degrees (overrides settings)
    /// Model files load in a child process running this executable (relief itself: mesh/isolated_load.h), so
    /// a loader's abort() ends the child, not the viewer; empty: in this process (tests).
    std::string mesh_loader;
    bool allow_files_outside_folder = false;  ///< --allow-outside-files (glTF uris beyond the model's folder)
    /// For tests and screenshots in docs: a fixed animation clock and timing figures shown as "--", so the
    /// same command gives the same pixels.
    bool deterministic = false;
    /// A frame that needs a new technique scene waits for its preparation instead of drawing the old one
    /// meanwhile: scripted runs (--frames N, --screenshot) show the same panes whatever the machine's speed.
    /// Deterministic runs always do.
    bool wait_for_scene = false;
    /// Tests only: called on a background job's thread ("scene" or "bake") before the job's work, so a test
    /// can hold a job there and watch the frames go on. Unset in the application.
    std::function<void(const std::string& job)> job_hook;
};

class Viewer {
public:
    /// Needs a current GL context and a current ImGui context. Throws relief::Error for bad options
    /// (unknown pane id, bad --set); files that fail to load become on-screen messages instead.
    Viewer(ViewerOptions options, const renderer::ShaderLibrary& library);
    ~Viewer();

    /// Handles input, builds the UI and renders the panes into the default framebuffer (or whatever
    /// framebuffer 0 means to the host). Call between ImGui::NewFrame() and ImGui::Render().
    void frame(const FrameInput& input);

    /// A screenshot the user asked for this frame (key F12 or the button), to be read after the UI is drawn.
    std::optional<std::string> take_screenshot_request();
    /// Key F11: captures the next frame's panes with RenderDoc's in-app API (renderer/renderdoc_capture.h) into
    /// relief-DATE-TIME.rdc in the working directory, when RenderDoc is loaded in this process (the viewer
    /// started under qrenderdoc or renderdoccmd: its hooks must see the GL context from its creation); else a
    /// message says how to start it so. Returns whether a capture was armed.
    bool request_capture();
    /// Called by the host once a screenshot is written (or failed): shows a message.
    void report_screenshot(const std::string& path, const std::string& error);

    bool quit_requested() const { return quit_requested_; }
    const ViewerSettings& settings() const { return settings_; }
    /// The UI edits these; hosts and tests may too (changes apply from the next frame).
    ViewerSettings& edit_settings() { return settings_; }
    /// Rebuilds every program whose files changed on disk now (frames do it every 0.5 s).
    void check_shaders_now();
    /// Saves the settings file (no-op without a settings path). Errors become a message.
    void save_settings_now();
    /// Loads a file as it would be if dropped on the window.
    void open_file(const std::string& path);
    const MessageLog& messages() const { return messages_; }
    /// The map slots; slot(kind).source says where a map came from ("scene: bricks ...", a path, "map
    /// generator"; empty if none).
    const MapSlots& maps() const { return maps_; }
    /// Triangles drawn in the last frame, over all panes.
    size_t last_frame_triangles() const { return pane_renderer_.last_triangles(); }
    /// The shown panes: technique, cost, and (with the error heat map) every error kind against the truth.
    const std::vector<Pane>& panes() const { return pane_renderer_.panes(); }
    /// What the panes show. scene().technique_scene(): what the technique panes draw (null before the second
    /// frame and for a model without UVs). scene().preparing(): from a change that needs a new technique scene
    /// (a model, maps, scene parameters) until the frame that puts it in place; meanwhile the panes draw the
    /// previous scene and say "preparing" (the CPU part runs in the background; deterministic runs wait).
    /// scene().jobs().model_loading(): a model file loads, the current mesh stays meanwhile and settings().mesh
    /// names it until the new one is in; jobs().pane_mesh_preparing(): a pane's own mesh (ground truth, dense
    /// mesh) for changed parameters is made, the pane draws its previous values meanwhile.
    const ViewerScene& scene() const { return scene_; }
    /// A pane's (or "scene"'s) parameter values by its values key (Pane::values_key: the technique id for a
    /// technique's first pane, "id#2", "id#3" for its copies): the UI edits them; tests may too (next frame).
    ParamValues& edit_values(const std::string& key) { return values_.at(key); }
    /// A pane's scene values by its values key: the base scene's ("scene") with the pane's own scene keys over
    /// them. A pane whose scene values differ from the base scene's draws in a scene of its own (same mesh,
    /// maps, camera and light). The UI and tests may edit them: the next frame shows the edit.
    ParamValues& edit_pane_scene_values(const std::string& key) { return pane_scene_values_.at(key); }
    /// After an edit of the "scene" values (the Scene panel commits so): the panes' own scene keys stay, every
    /// other scene value follows the base scene, which is remade.
    void scene_values_committed();
    /// Shows a copy of pane `index` right after it, with the same values (from then on its own).
    void duplicate_pane(size_t index);
    /// Takes pane `index` away.
    void remove_pane(size_t index);
    /// True while a background job (map stack, bake, scene preparation, a pane's mesh) runs.
    bool busy() const;

    /// The Bake panel: its request, job and last result (tests drive it as the panel's buttons do).
    BakePanel& bake() { return bake_; }
    /// The map generator panel (settings().generator_open shows it).
    MapGeneratorPanel& generator() { return generator_; }
    /// False until a frame has drawn every pane with its technique and the scene's maps. The first frame
    /// only shows the window and the UI; the technique scene (maps) is made at the start of the second.
    bool complete_frame_drawn() const { return complete_frame_drawn_; }
    /// The camera the panes draw from this frame (after the mode, the fit and the orthographic toggle).
    renderer::Camera current_camera() const { return scene_view().camera; }
    /// The cameras (tests drive the arcball as the mouse does; view_flags() gives the `relief render` flags
    /// of this view, shown in the Scene panel).
    ViewCameras& cameras() { return cameras_; }
    /// The pane ids currently shown.
    std::vector<std::string> pane_ids() const;
    /// The ray-march inspector (key I toggles its mode; a click on a parallax-family pane inspects a pixel).
    InspectorPanel& inspector() { return inspector_; }

private:
    std::vector<ShownPane> shown_techniques() const;  ///< the panes (in order), then the heat map's truth
    /// The values `values_key`'s pane of technique `t` draws with: the truth's raised to the finest pane's.
    /// `settled` (may be null): false while that raise is not known yet (ShownPane::values_settled).
    ParamValues drawn_values_for(const TechniquePane& t, const std::string& values_key, bool* settled) const;
    void load_map(MapSlot kind, const std::string& path);  ///< into its slot, remembered in the settings
    renderer::SceneView scene_view() const;

    // per frame
    void handle_input(const FrameInput& in, Rect scene_area);
    void inspect_click(glm::vec2 mouse, Rect scene_area);  ///< inspect mode: the pixel under the mouse
    void rebuild_panes();
    /// settings.panes from the panes' current values (a copy's text holds what differs from its technique's).
    void sync_pane_texts();

    ViewerOptions options_;
    const renderer::ShaderLibrary& library_;
    ViewerSettings settings_;
    MessageLog messages_;                        ///< before the panels that report to it
    std::map<std::string, ParamValues> values_;  ///< per technique id, per copy pane ("id#2"), and "scene"
    std::vector<std::string> synced_panes_;      ///< settings.panes as sync_pane_texts left it (else: edited)
    /// Per values key, the pane's scene values (committed_scene_ with the pane's own scene keys over it).
    std::map<std::string, ParamValues> pane_scene_values_;
    ParamValues committed_scene_;  ///< the "scene" values as last committed: panes' own scene keys are relative to it
    std::vector<std::unique_ptr<TechniquePane>> techniques_;  ///< every technique of the registry, in its order
    PaneRenderer pane_renderer_;  ///< the shown panes, their targets and costs, the viewer's own programs

    bool complete_frame_drawn_ = false;
    int frames_seen_ = 0;
    MapSlots maps_;
    ViewCameras cameras_;
    ViewerScene scene_;  ///< after what its context refers to
    bool dragging_wipe_ = false;
    InspectorPanel inspector_{messages_};
    bool mouse_left_before_ = false;  ///< last frame's left button (a click is its press)

    double next_reload_check_ = 0.0;

    FrameHistory frame_history_;
    float last_cpu_ms_ = 0.0f;
    double clock_seconds_ = 0.0;
    std::chrono::steady_clock::time_point last_frame_start_{};

    MapGeneratorPanel generator_;
    int applied_generator_serial_ = 0;

    BakePanel bake_;

    SidePanel side_panel_;  ///< after everything it edits

    std::optional<std::string> screenshot_request_;
    std::optional<renderer::RenderDocCapture> renderdoc_;  ///< made by the first F11 with RenderDoc loaded
    bool capture_next_frame_ = false;
    bool quit_requested_ = false;
};

/// The panes shown when neither the command line nor the settings name any: the baseline and three
/// techniques of rising cost. The ground truth (~0.6 s a frame on llvmpipe) is one tick away.
std::vector<std::string> default_pane_ids();

}  // namespace relief::viewer
