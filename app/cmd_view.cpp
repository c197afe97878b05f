// SPDX-License-Identifier: MIT
#include "app/commands.h"
#include "app/scene_flags.h"
#include "app/technique_flags.h"
#include "app/viewer/hosts.h"
#include "app/viewer/map_textures.h"
#include "core/error.h"
#include "core/input_file.h"
#include "mesh/primitives.h"
#include "renderer/techniques/registry.h"
#include "renderer/variant_panes.h"

#include <algorithm>
#include <filesystem>

namespace relief::app {

namespace {

void require_file(const std::string& flag, const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error(path + ": file not found (" + flag + ")");
    if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a directory, not a file (" + flag + ")");
    check_input_file(path);  // a FIFO or device would block the viewer's loader
}

}  // namespace

CommandSpec view_command() {
    const auto started = std::chrono::steady_clock::now();
    CommandSpec c;
    c.name = "view";
    c.summary = "the interactive viewer: every technique and map generator live, with frame costs (needs a display)";
    c.synopsis =
        "relief view [FILE...] [--mesh NAME|PATH] [--height PNG] [--normal PNG] [--albedo PNG] [--techniques LIST] [--pane ID[:KEY=V,...]]... [--view Y,P[,D]] [--ortho] [--light AZ,EL] [flags]";
    c.description =
        "Opens a window (X11, or Xvfb). FILEs are opened as if dropped on the window: models by extension, images as "
        "height, normal or albedo maps by name. Settings (window size, panes, light, ...) are remembered in a JSON file. "
        "With --frames N the viewer renders N frames, writes --screenshot if given, and exits. The Scene panel shows the "
        "--view/--ortho/--light flags of the current camera and light; `relief render` takes the same.";
    c.flags = {
        {"mesh", "NAME|PATH", "built-in mesh (plane, sphere, cube, torus) or a model file"},
        {"height", "PNG", "height map"},
        {"normal", "PNG", "tangent-space normal map"},
        {"albedo", "PNG", "colour map (sRGB)"},
        {"techniques", "LIST", "comma-separated technique ids, or 'all': a pane each (before the --pane panes)"},
        {"pane", "ID[:KEY=V,...]",
         "a pane: a technique with its own parameters (its keys, or scene keys: a scene of its own; repeat a technique to compare)",
         true},
        {"layout", "NAME", "single, grid or wipe"},
        {"set", "ID.KEY=VALUE", "set a technique parameter", true},
        {"size", "WxH", "window size (default: remembered, else 1280x720)"},
        {"frames", "N", "render N frames, then exit (1..100000)"},
        {"screenshot", "OUT.png", "with --frames: save the last frame to OUT.png"},
        {"bake-high", "MODEL", "the high-poly of the Bake panel (baked onto the current mesh with its Bake button)"},
        {"settings", "PATH", "settings file (default: $XDG_CONFIG_HOME/relief/viewer.json)"},
        {"deterministic", "", "fixed animation clock, timings shown as '--': reproducible screenshots"},
        {"allow-outside-files", "",
         "glTF: read buffers and images whose uri is absolute or leaves the model's folder"}};
    for (const FlagSpec& f : camera_flag_specs()) c.flags.push_back(f);
    c.max_positionals = 8;
    c.run = [started](const ParsedArgs& args) {
        viewer::WindowRunOptions run;
        run.started = started;
        viewer::ViewerOptions& v = run.viewer;
        v.settings_path = args.get("settings", viewer::default_settings_path());
        // Models load in a child relief process: a library's abort() on a hostile file cannot end the viewer.
        std::error_code exe_error;
        v.mesh_loader = std::filesystem::read_symlink("/proc/self/exe", exe_error).string();
        v.allow_files_outside_folder = args.has("allow-outside-files");
        if (args.has("mesh")) {
            const std::string m = args.get("mesh");
            const auto names = mesh::builtin_mesh_names();
            if (std::find(names.begin(), names.end(), m) == names.end()) require_file("--mesh", m);
            v.mesh = m;
        }
        for (const char* flag : {"height", "normal", "albedo"}) {
            if (!args.has(flag)) continue;
            require_file(std::string("--") + flag, args.get(flag));
        }
        if (args.has("height")) v.height_map = args.get("height");
        if (args.has("normal")) v.normal_map = args.get("normal");
        if (args.has("albedo")) v.albedo_map = args.get("albedo");
        for (const std::string& f : args.positionals()) {
            require_file("FILE", f);
            if (viewer::is_model_path(f)) v.mesh = f;
            else if (viewer::is_image_path(f)) {
                const viewer::MapSlot kind = viewer::guess_map_kind(f);
                (kind == viewer::MapSlot::Height ? v.height_map : kind == viewer::MapSlot::Normal ? v.normal_map : v.albedo_map) = f;
            } else {
                throw Error(f + ": not a model (obj, fbx, gltf, glb, ply, dae, stl) or image (png, jpg, tga, bmp)");
            }
        }
        if (args.has("bake-high")) {
            require_file("--bake-high", args.get("bake-high"));
            v.bake_high = args.get("bake-high");
        }
        // --techniques then --pane, as relief render takes them; every --set and --pane checked now (exit 2), not
        // as a message in the window. A pane's scene keys (height_bits=8) give it a scene of its own.
        const std::map<std::string, renderer::ParamValues> values = technique_values_from(args);
        if (args.has("techniques")) v.panes = technique_ids_from(args, "");
        for (const std::string& p : args.get_all("pane")) v.panes.push_back(p);
        for (const std::string& text : v.panes) as_usage([&] { return renderer::parse_pane_spec(text, values); });
        if (args.has("layout")) v.layout = layout_flag(args);
        v.parameter_overrides = args.get_all("set");
        if (args.has("view")) {
            const ViewFlag f = parse_view_flag(args.get("view"));
            v.view = viewer::ViewerOptions::InitialView{f.yaw_degrees, f.pitch_degrees, f.distance};
        }
        v.orthographic = args.has("ortho");
        if (args.has("light")) {
            const LightFlag f = parse_light_flag(args.get("light"));
            v.light = glm::vec2(f.azimuth_degrees, f.elevation_degrees);
        }
        v.deterministic = args.has("deterministic");
        if (args.has("size")) run.size = args.get_size("size", {1280, 720}, 64, 8192);
        run.frames = args.get_int("frames", 0, 1, 100000);
        run.screenshot_path = args.get("screenshot");
        if (!run.screenshot_path.empty() && run.frames == 0) throw UsageError("--screenshot needs --frames N");
        std::vector<std::string> inputs = args.positionals();
        for (const char* flag : {"mesh", "height", "normal", "albedo", "bake-high"})
            if (args.has(flag)) inputs.push_back(args.get(flag));
        check_outputs(args, {{"screenshot", {".png"}}}, inputs);
        return viewer::run_viewer_window(run);
    };
    return c;
}

}  // namespace relief::app
