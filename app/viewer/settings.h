// SPDX-License-Identifier: MIT
#pragma once
// What the viewer remembers between runs, as plain data with in-class defaults, saved as a small JSON file
// (default $XDG_CONFIG_HOME/relief/viewer.json, else ~/.config/relief/viewer.json; `relief view
// --settings PATH` picks another). Reading accepts partial or unknown keys: a missing key keeps its default,
// a broken file gives defaults plus a one-line warning, never a failure.
#include "renderer/pane_layout.h"

#include <glm/glm.hpp>

#include <map>
#include <string>
#include <vector>

namespace relief::viewer {

using renderer::PaneLayout;  // the one layout rule, shared with `relief render`: renderer/pane_layout.h
enum class CameraMode { Orbit, Fly, Arcball };
/// What the panes show: the technique's shading or one of the debug views.
/// HeightColor is the seed's RecolorFromY (Height Maker): grey by (y - min y) / (max y - min y) of the mesh.
/// Fetches (after the views with a debug-surface program, as BasisAngle) draws the parallax family's panes with their
/// fetch-count view (renderer/fetch_view.h) and every other pane with its technique. BasisAngle: the angle between the
/// mesh's MikkTSpace and per-triangle tangent frames (renderer/basis_angle.h).
enum class DebugView {
    Off,
    UvChecker,
    WorldNormal,
    Tangent,
    Bitangent,
    TbnBasis,
    HeightMap,
    NormalMap,
    HeightColor,
    Fetches,
    BasisAngle
};

const char* to_string(PaneLayout v);
const char* to_string(CameraMode v);
const char* to_string(DebugView v);
const char* label(DebugView v);  ///< for the UI: "UV checker", ...

struct LightSettings {
    float azimuth_degrees = -45.0f;   ///< around +Y, 0 = towards +Z
    float elevation_degrees = 30.0f;  ///< above the XZ plane
    bool point_light = false;
    float point_distance = 2.5f;      ///< point light: distance from the origin along the direction
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    bool animate = false;
    float animation_degrees_per_second = 30.0f;
};

struct ViewerSettings {
    int window_width = 1280;
    int window_height = 720;
    bool ui_visible = true;
    std::string mesh = "sphere";       ///< a built-in mesh name, or a model path
    PaneLayout layout = PaneLayout::Grid;
    std::vector<std::string> panes;     ///< technique ids, in order; empty = the default selection
    float wipe_position = 0.5f;         ///< wipe: the divider's place across the scene area, 0..1
    CameraMode camera_mode = CameraMode::Orbit;
    bool orthographic = false;          ///< every camera mode; the orbit/arcball view size is kept at the target
    LightSettings light;
    DebugView debug_view = DebugView::Off;
    bool wireframe = false;
    bool show_normals = false, show_tangents = false, show_bitangents = false;
    float debug_line_length = 0.05f;    ///< world units
    bool error_heat_map = false;
    bool show_profiler = true;
    bool generator_open = false;        ///< the map generator window
    std::string height_map, normal_map, albedo_map;  ///< paths of maps loaded from files (empty = default maps)
    std::map<std::string, std::string> parameters;   ///< "technique.key" → value text, as `--set` takes it (non-defaults only)
};

std::string default_settings_path();
/// Reads `path`; a missing file gives defaults. `warning` receives one line if the file was unreadable.
ViewerSettings load_settings(const std::string& path, std::string* warning);
/// Writes atomically, creating the directory. Throws relief::Error naming the path on failure.
void save_settings(const std::string& path, const ViewerSettings& settings);
std::string settings_to_json(const ViewerSettings& settings);
/// Parses JSON text over the defaults; throws relief::Error("settings: ...") when the text is not JSON.
ViewerSettings settings_from_json(const std::string& text);

}  // namespace relief::viewer
