// SPDX-License-Identifier: MIT
#pragma once
// The viewer's side panel: one ImGui window of collapsing sections (scene and camera, light, techniques and
// their parameters, maps and relief, bake, debug views, profiler, messages). It edits the viewer's state
// through an explicit view of it (State, references to the viewer's members) and asks the viewer for what
// needs more than an edit (Actions: load a mesh or map, fit the view, ...), called at once, as the buttons are
// pressed. Drawn in viewer_ui.cpp.
#include "app/viewer/bake_panel.h"
#include "app/viewer/cameras.h"
#include "app/viewer/frame_stats.h"
#include "app/viewer/map_generator.h"
#include "app/viewer/map_textures.h"
#include "app/viewer/messages.h"
#include "app/viewer/pane_renderer.h"
#include "app/viewer/pane_source.h"
#include "app/viewer/settings.h"
#include "app/viewer/view_cameras.h"
#include "mesh/mesh.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace relief::viewer {

class SidePanel {
public:
    /// What the panel shows and edits: the viewer's members, which outlive the panel.
    struct State {
        ViewerSettings& settings;
        std::map<std::string, ParamValues>& values;  ///< per technique id, per copy pane ("pom#2"), and "scene"
        std::map<std::string, ParamValues>& pane_scene_values;  ///< per pane values key: the pane's scene values
        const std::vector<std::unique_ptr<TechniquePane>>& techniques;
        const mesh::Mesh& mesh;
        const SceneMap& height;
        const SceneMap& normal;
        const SceneMap& albedo;
        OrbitCamera& orbit;  ///< a change of camera mode starts the new camera where the old one was
        FlyCamera& fly;
        ArcballCamera& arcball;
        const PaneRenderer& panes;  ///< the profiler's per-pane costs
        const FrameHistory& frame_history;
        const float& last_cpu_ms;
        const MessageLog& messages;
        MapGeneratorPanel& generator;
        BakePanel& bake;
        bool deterministic = false;  ///< timings hidden
    };
    /// What the panel asks of the viewer.
    struct Actions {
        std::function<void(const std::string& name_or_path)> load_mesh;
        std::function<void(Fit which)> fit;
        std::function<std::string()> view_flags;
        std::function<void()> panes_changed;           ///< settings.panes was edited
        std::function<void(size_t pane)> duplicate_pane;  ///< a copy of the pane after it, with its own values
        std::function<void(size_t pane)> remove_pane;
        std::function<void()> scene_params_committed;  ///< an edit of the "scene" values finished
        std::function<void()> pane_scene_committed;    ///< an edit of a pane's own scene values finished
        std::function<void(MapSlot slot, const std::string& path)> load_map;
        std::function<void()> restore_scene_maps;
        std::function<void()> screenshot;
        std::function<void()> save_settings;
        std::function<void()> reload_shaders;
    };
    SidePanel(State state, Actions actions) : state_(std::move(state)), actions_(std::move(actions)) {}

    /// The technique whose explanation and parameters the Techniques section shows (an index of `techniques`).
    void select_technique(int index) { selected_technique_ = index; }
    /// Draws the panel's window at the top left, `width` x `height` pixels. Needs a current ImGui frame.
    void draw(float width, float height);

private:
    void draw_scene_section();
    void draw_light_section();
    bool draw_light_gizmo();
    void draw_panes_section();
    void draw_pane_controls(const TechniquePane& t);
    void draw_pane_scene_controls(const TechniquePane& t, const Pane& pane);
    void draw_maps_section();
    void draw_debug_section();
    void draw_profiler_section();
    void draw_messages_section();

    State state_;
    Actions actions_;
    char path_input_[4][512] = {};  ///< height, normal, albedo map paths; the model path
    int selected_technique_ = 0;
    /// The pane whose values the Techniques section edits (an index of the shown panes), -1: the selected
    /// technique's (its first pane's).
    int selected_pane_ = -1;
    /// The selected pane's scene values while they are edited (written to State::pane_scene_values when an
    /// edit is committed, so a drag does not make a scene per step), and whose they are.
    ParamValues pane_scene_edit_;
    std::string pane_scene_edit_key_;
};

}  // namespace relief::viewer
