// SPDX-License-Identifier: MIT
#include "app/viewer/viewer.h"

#include "app/viewer/param_controls.h"
#include "core/error.h"
#include "maps/image_io.h"
#include "maps/normal_encoding.h"
#include "mesh/mesh_io.h"
#include "mesh/primitives.h"
#include "renderer/gl_context.h"
#include "renderer/techniques/registry.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace relief::viewer {

namespace {

constexpr double kReloadCheckSeconds = 0.5;
constexpr float kPanelWidth = 370.0f;

bool is_builtin_mesh(const std::string& name) {
    const std::vector<std::string> builtins = mesh::builtin_mesh_names();
    return std::find(builtins.begin(), builtins.end(), name) != builtins.end();
}

}  // namespace

std::vector<std::string> default_pane_ids() { return {"phong", "bump", "normal", "pom"}; }

Viewer::Viewer(ViewerOptions options, const renderer::ShaderLibrary& library)
    : options_(std::move(options)),
      library_(library),
      pane_renderer_(library_, renderer::query_gl_info().timer_queries_trustworthy),
      jobs_(SceneJobs::Context{.mesh_loader = options_.mesh_loader,
                               .allow_files_outside_folder = options_.allow_files_outside_folder,
                               .job_hook = options_.job_hook,
                               .wait = options_.deterministic || options_.wait_for_scene}),
      bake_(BakePanel::Context{.low_poly = mesh_,
                               .low_poly_name = settings_.mesh,
                               .messages = messages_,
                               .mesh_loader = options_.mesh_loader,
                               .allow_files_outside_folder = options_.allow_files_outside_folder,
                               .job_hook = options_.job_hook}),
      side_panel_(SidePanel::State{.settings = settings_,
                                   .values = values_,
                                   .techniques = techniques_,
                                   .mesh = mesh_,
                                   .height = maps_.height,
                                   .normal = maps_.normal,
                                   .albedo = maps_.albedo,
                                   .orbit = cameras_.orbit,
                                   .fly = cameras_.fly,
                                   .arcball = cameras_.arcball,
                                   .panes = pane_renderer_,
                                   .frame_history = frame_history_,
                                   .last_cpu_ms = last_cpu_ms_,
                                   .messages = messages_,
                                   .generator = generator_,
                                   .bake = bake_,
                                   .deterministic = options_.deterministic},
                  SidePanel::Actions{
                      .load_mesh = [this](const std::string& name) { load_mesh(name); },
                      .fit = [this](Fit which) { cameras_.fit(which, settings_.camera_mode); },
                      .view_flags = [this] { return cameras_.view_flags(settings_); },
                      .panes_changed = [this] { rebuild_panes(); },
                      .scene_params_committed = [this] { scene_dirty_ = true; },
                      .load_map = [this](MapSlot slot, const std::string& path) { load_map(slot, path); },
                      .restore_scene_maps =
                          [this] {
                              if (maps_.restore_scene_maps(technique_scene_.get())) scene_dirty_ = true;
                              settings_.height_map.clear();
                              settings_.normal_map.clear();
                              settings_.albedo_map.clear();
                          },
                      .screenshot = [this] { screenshot_request_ = ""; },
                      .save_settings = [this] { save_settings_now(); },
                      .reload_shaders = [this] { reload_all_programs(techniques_, pane_renderer_, messages_); }}) {
    std::string warning;
    if (!options_.settings_path.empty()) settings_ = load_settings(options_.settings_path, &warning);
    if (!warning.empty()) messages_.add(MessageLevel::Warning, warning);
    if (options_.layout) settings_.layout = *options_.layout;

    for (const renderer::TechniqueInfo& info : renderer::all_technique_infos())
        techniques_.push_back(std::make_unique<TechniquePane>(library_, info));
    values_ = renderer::default_param_values();

    // Command-line pane ids and --set values are checked strictly (a typo is a one-line error); the ones
    // remembered in the settings file only produce a message.
    for (const std::string& id : options_.panes) {
        if (!find_technique(techniques_, id)) {
            std::string valid;
            for (auto& t : techniques_) valid += (valid.empty() ? "" : ", ") + t->id();
            throw Error("--pane: unknown technique '" + id + "' (valid: " + valid + ")");
        }
    }
    for (const auto& [key, value] : settings_.parameters) {
        try {
            renderer::apply_set_arguments({key + "=" + value}, values_);
        } catch (const Error& e) {
            messages_.add(MessageLevel::Warning, std::string("settings: ") + e.what());
        }
    }
    renderer::apply_set_arguments(options_.parameter_overrides, values_);

    if (options_.orthographic) settings_.orthographic = true;
    if (options_.light) {
        settings_.light.azimuth_degrees = options_.light->x;
        settings_.light.elevation_degrees = options_.light->y;
        settings_.light.point_light = false;
        settings_.light.animate = false;
    }
    if (options_.view) {
        cameras_.set_initial_view(*options_.view);
        settings_.camera_mode = CameraMode::Orbit;
    }
    if (!options_.panes.empty()) settings_.panes = options_.panes;
    if (settings_.panes.empty()) settings_.panes = default_pane_ids();
    rebuild_panes();
    if (pane_renderer_.panes().empty()) {
        settings_.panes = default_pane_ids();
        rebuild_panes();
    }

    // The panel explains the most advanced technique on screen first.
    for (size_t i = 0; i < techniques_.size(); ++i)
        if (!pane_renderer_.panes().empty() && techniques_[i].get() == pane_renderer_.panes().back().source)
            side_panel_.select_technique(int(i));

    load_mesh(options_.mesh.value_or(settings_.mesh));
    const auto map_path = [](const std::optional<std::string>& cli, const std::string& remembered) {
        return cli ? *cli : remembered;
    };
    if (const std::string p = map_path(options_.height_map, settings_.height_map); !p.empty()) load_map(MapSlot::Height, p);
    if (const std::string p = map_path(options_.normal_map, settings_.normal_map); !p.empty()) load_map(MapSlot::Normal, p);
    if (const std::string p = map_path(options_.albedo_map, settings_.albedo_map); !p.empty()) load_map(MapSlot::Albedo, p);

    if (options_.bake_high) {
        bake_.set_high_poly(*options_.bake_high);
        bake_.open_section();
    }
}

Viewer::~Viewer() = default;

// ---------------------------------------------------------------------------------------------------------------------
// Scene

void Viewer::load_mesh(const std::string& name_or_path) {
    if (is_builtin_mesh(name_or_path)) {
        set_mesh(mesh::make_builtin(name_or_path), name_or_path);
    } else if (is_model_path(name_or_path)) {
        // Model files load in the background (Assimp, tangents); the current mesh stays until the new one is in.
        jobs_.load_model(name_or_path);
        if (jobs_.waits()) take_model_result();  // scripted runs: the frame that asks shows it
    } else {
        messages_.add(
            MessageLevel::Error,
            "mesh: '" + name_or_path + "' is neither a built-in mesh (plane, sphere, cube, torus) nor a model file");
        if (!gpu_mesh_ && !jobs_.model_loading()) set_mesh(mesh::make_builtin("sphere"), "sphere");
    }
}

void Viewer::take_model_result() {
    // A queued request starts as one is taken: in waiting runs it is done at once, so take it too.
    while (std::optional<SceneJobs::ModelLoad> load = jobs_.take_model()) {
        if (load->loaded) {
            messages_.add(
                MessageLevel::Info,
                load->path + ": " + load->loaded->report.summary() +
                    (load->loaded->mesh.has_uvs ? "" : " (no UVs: the UV and map debug views show nothing useful)"));
            set_mesh(std::move(load->loaded->mesh), load->path);
        } else {
            messages_.add(MessageLevel::Error, load->error);
            if (!gpu_mesh_ && !jobs_.model_loading()) set_mesh(mesh::make_builtin("sphere"), "sphere");
        }
        if (!jobs_.waits()) break;
    }
}

void Viewer::set_mesh(mesh::Mesh m, const std::string& name_or_path) {
    mesh_ = std::move(m);
    gpu_mesh_ = renderer::GpuMesh(mesh_);
    mesh_is_builtin_ = is_builtin_mesh(name_or_path);
    settings_.mesh = name_or_path;
    cameras_.set_mesh(mesh_);
    mesh_y_range_ = glm::vec2(0.0f, 1.0f);
    if (!mesh_.vertices.empty()) {
        mesh_y_range_ = glm::vec2(mesh_.vertices[0].position.y);
        for (const mesh::Vertex& v : mesh_.vertices) mesh_y_range_ = glm::vec2(std::min(mesh_y_range_.x, v.position.y), std::max(mesh_y_range_.y, v.position.y));
    }
    scene_dirty_ = true;
}

void Viewer::update_technique_scene() {
    // One preparation at a time: a change while one runs waits for it (its result, stale by then, is
    // dropped), so no request ever blocks the UI thread on a join.
    if (jobs_.scene_done()) take_scene_result();
    if (!scene_dirty_ || jobs_.scene_running()) return;
    scene_dirty_ = false;
    // Built-in meshes keep their own UV tiling and view; a loaded model goes in as it is (it needs UVs: without
    // them the panes fall back to plain shading, labelled). Loaded or generated height / normal maps replace
    // the scene's bricks; otherwise the scene makes its own from the scene parameters and shows them.
    SceneJobs::SceneInputs inputs;
    inputs.maps = maps_.scene_inputs();
    inputs.scene_params = values_.at("scene");
    // Lazy maps a shown pane needs are made with the rest, not later on the UI thread; so are the shown panes'
    // own meshes (the ground truth's displaced mesh, dense meshes).
    inputs.maps_ahead = renderer::kNeedsNoMaps;
    for (const Pane& p : pane_renderer_.panes()) {
        inputs.maps_ahead |= p.source->info().maps;
        inputs.pane_values.emplace_back(p.source->id(), values_.at(p.source->id()));
    }
    if (!mesh_is_builtin_) inputs.model = std::make_shared<const mesh::Mesh>(mesh_);
    inputs.builtin_name = settings_.mesh;
    jobs_.start_scene(std::move(inputs));
    if (jobs_.waits()) take_scene_result();  // screenshots, goldens: the frame that asks draws it
}

void Viewer::take_scene_result() {
    std::string error;
    std::unique_ptr<renderer::TechniqueSceneData> data = jobs_.take_scene(&error);
    if (scene_dirty_) return;  // something changed meanwhile: the next preparation replaces this one
    scene_ready_ = true;
    technique_scene_.reset();
    try {
        if (!data) throw Error(error.empty() ? std::string("scene preparation stopped") : error);
        technique_scene_ = std::make_unique<renderer::TechniqueScene>(std::move(*data));  // the GL uploads, here
        drawn_values_.clear();  // the panes' own meshes for the current values came with the scene
    } catch (const Error& e) {
        messages_.add(MessageLevel::Error, e.what());
        return;
    }
    maps_.scene_made(*technique_scene_);
}

void Viewer::update_pane_meshes() {
    if (!technique_scene_) return;
    if (jobs_.pane_mesh_done()) {
        std::string error;
        std::unique_ptr<SceneJobs::PaneMesh> made = jobs_.take_pane_mesh(&error);
        if (!error.empty()) messages_.add(MessageLevel::Error, error);
        // Made for this scene (its key starts with the scene's cache key): filed for the pane's next draw, in
        // place of any earlier one of the same technique that was not drawn (values passed over while dragging).
        std::string prefix = technique_scene_->cache_key();
        prefix += '|';
        if (made && made->key.rfind(prefix, 0) == 0) {
            prefix += made->id;
            prefix += '|';
            technique_scene_->drop_prepared_meshes(prefix);
            technique_scene_->add_prepared_mesh(made->key, std::move(made->mesh));
        }
    }
    std::vector<TechniquePane*> shown;
    for (const Pane& p : pane_renderer_.panes()) shown.push_back(p.source);
    if (settings_.error_heat_map)
        if (TechniquePane* truth = find_truth(techniques_)) shown.push_back(truth);
    for (TechniquePane* t : shown) {
        if (!t->ensure_built()) continue;
        const std::string& id = t->id();
        const ParamValues& wanted = values_.at(id);
        const auto drawn = drawn_values_.find(id);
        if (drawn != drawn_values_.end() && drawn->second.to_string() == wanted.to_string()) continue;
        const std::optional<std::string> key = t->prepared_mesh_key(*technique_scene_, wanted);
        const bool same_mesh = drawn != drawn_values_.end() && key == t->prepared_mesh_key(*technique_scene_, drawn->second);
        if (!key || same_mesh || technique_scene_->has_prepared_mesh(*key)) {
            drawn_values_.insert_or_assign(id, wanted);  // nothing to make: the change shows at once
            continue;
        }
        if (jobs_.pane_mesh_running()) continue;  // one at a time; this one's turn comes when it ends
        jobs_.start_pane_mesh(technique_scene_->data(), id, wanted);
        if (jobs_.waits()) {  // screenshots, goldens: shown in this frame
            update_pane_meshes();
            return;
        }
    }
}

void Viewer::load_map(MapSlot kind, const std::string& path) {
    if (!maps_.load(kind, path, messages_)) return;
    scene_dirty_ = true;  // the panes follow (next frame)
    (kind == MapSlot::Height   ? settings_.height_map
     : kind == MapSlot::Normal ? settings_.normal_map
                               : settings_.albedo_map) = path;
}

void Viewer::open_file(const std::string& path) {
    if (is_model_path(path)) load_mesh(path);
    else if (is_image_path(path)) load_map(guess_map_kind(path), path);
    else
        messages_.add(MessageLevel::Error,
                      path + ": not a model (obj, fbx, gltf, glb, ply, dae, stl) or image (png, jpg, tga, bmp)");
}

renderer::SceneView Viewer::scene_view() const {
    renderer::SceneView v = technique_scene_ ? technique_scene_->view() : renderer::SceneView{};
    v.camera = cameras_.camera(settings_.camera_mode, settings_.orthographic);
    apply_light_settings(settings_.light, cameras_.scene_radius(), v.light);
    return v;
}

void Viewer::rebuild_panes() {
    std::vector<std::string> known;
    std::vector<TechniquePane*> sources;
    for (const std::string& id : settings_.panes) {
        TechniquePane* t = find_technique(techniques_, id);
        if (!t || std::find(known.begin(), known.end(), id) != known.end()) continue;
        sources.push_back(t);
        known.push_back(id);
    }
    pane_renderer_.set_panes(sources);
    settings_.panes = known;
}

std::vector<std::string> Viewer::pane_ids() const {
    std::vector<std::string> ids;
    for (const Pane& p : pane_renderer_.panes()) ids.push_back(p.source->id());
    return ids;
}

void Viewer::check_shaders_now() {
    next_reload_check_ = clock_seconds_ + kReloadCheckSeconds;
    reload_changed_programs(techniques_, pane_renderer_, messages_);
}

bool Viewer::busy() const { return generator_.running() || bake_.running() || jobs_.busy(); }

std::optional<std::string> Viewer::take_screenshot_request() {
    std::optional<std::string> r = std::move(screenshot_request_);
    screenshot_request_.reset();
    return r;
}

void Viewer::report_screenshot(const std::string& path, const std::string& error) {
    if (error.empty()) messages_.add(MessageLevel::Info, "saved screenshot " + path);
    else messages_.add(MessageLevel::Error, error);
}

void Viewer::save_settings_now() {
    if (options_.settings_path.empty()) return;
    // Only values that differ from the declared defaults are remembered.
    settings_.parameters.clear();
    const std::map<std::string, ParamValues> defaults = renderer::default_param_values();
    for (const auto& [id, values] : values_) {
        const auto base = param_texts(defaults.at(id));
        for (const auto& [key, text] : param_texts(values))
            if (base.at(key) != text) settings_.parameters[id + "." + key] = text;
    }
    try {
        save_settings(options_.settings_path, settings_);
    } catch (const Error& e) {
        messages_.add(MessageLevel::Error, e.what());
    }
}

// ---------------------------------------------------------------------------------------------------------------------
// Frame

void Viewer::frame(const FrameInput& in) {
    const auto cpu_start = std::chrono::steady_clock::now();
    if (last_frame_start_.time_since_epoch().count() != 0) {
        frame_history_.add(float(std::chrono::duration<double, std::milli>(cpu_start - last_frame_start_).count()));
    }
    last_frame_start_ = cpu_start;
    clock_seconds_ += options_.deterministic ? 1.0 / 60.0 : in.dt_seconds;
    messages_.set_clock(clock_seconds_);
    if (in.framebuffer_width <= 0 || in.framebuffer_height <= 0) return;  // minimised: draw nothing

    settings_.window_width = in.framebuffer_width;
    settings_.window_height = in.framebuffer_height;
    const int panel = settings_.ui_visible ? int(std::min(kPanelWidth, 0.5f * float(in.framebuffer_width))) : 0;
    const Rect scene_area{panel, 0, in.framebuffer_width - panel, in.framebuffer_height};

    for (const std::string& f : in.dropped_files)
        if (!bake_.take_dropped_file(f)) open_file(f);  // the Bake panel's armed drop target takes a model first
    if (pane_ids() != settings_.panes) rebuild_panes();
    if (settings_.generator_open || generator_.running()) generator_.update();
    if (generator_.result_serial() != applied_generator_serial_) {
        applied_generator_serial_ = generator_.result_serial();
        // May mark the scene dirty: it is remade just below, in this frame.
        if (const maps::Map* r = generator_.result(); r && generator_.send_to_scene)
            scene_dirty_ |= maps_.take_generator_result(*r, generator_.output()->original);
    }
    if (const BakeOutput* baked = bake_.collect()) {  // may mark the scene dirty too
        const bool object_space_fits = technique_scene_ && technique_scene_->mesh_info().uv_tiles == glm::vec2(1.0f);
        scene_dirty_ |= maps_.take_bake(*baked, object_space_fits, messages_);
    }
    take_model_result();                                                // so may a model that finished loading
    // The first frame shows the window at once; the scene (its maps; the object-space bake only when a pane
    // needs it) is prepared from the second on, in the background.
    const bool first_frame = frames_seen_ == 0;
    if (!first_frame) update_technique_scene();
    ++frames_seen_;
    if (const auto placed =
            place_panes(settings_.layout, int(pane_renderer_.panes().size()), scene_area, settings_.wipe_position);
        !placed.empty()) {
        cameras_.update(float(placed[0].render.width) / float(std::max(placed[0].render.height, 1)),
                        settings_.camera_mode);
    }
    handle_input(in, scene_area);
    animate_light(settings_.light, options_.deterministic ? 1.0 / 60.0 : in.dt_seconds);
    if (clock_seconds_ >= next_reload_check_) check_shaders_now();
    if (settings_.ui_visible) side_panel_.draw(float(scene_area.x), float(in.framebuffer_height));
    generator_.draw(&settings_.generator_open);
    if (!first_frame) update_technique_scene();  // a change made in the panels (deterministic: shown at once)
    update_pane_meshes();

    const PaneFrame shown{.settings = settings_,
                          .scene = technique_scene_.get(),
                          .drawn_values = drawn_values_,
                          .scene_ready = scene_ready_,
                          .scene_preparing = scene_preparing(),
                          .mesh = gpu_mesh_,
                          .mesh_triangles = mesh_.triangle_count(),
                          .mesh_y_range = mesh_y_range_,
                          .scene_radius = cameras_.scene_radius(),
                          .height = maps_.height,
                          .normal = maps_.normal,
                          .albedo = maps_.albedo,
                          .truth = find_truth(techniques_),
                          .messages = messages_};
    complete_frame_drawn_ |= pane_renderer_.render(in.output_framebuffer, in.framebuffer_width, in.framebuffer_height,
                                                   scene_area, scene_view(), shown);
    draw_pane_labels(scene_area);  // after rendering, so labels show this frame's costs
    draw_toasts(scene_area);
    // CPU time of the frame: everything but the panes' measured GPU waits (glFinish on llvmpipe).
    double gpu_wait_ms = 0.0;
    for (const Pane& p : pane_renderer_.panes())
        if (p.timing_source == renderer::TimingSource::CpuGlFinish && p.cost.valid) gpu_wait_ms += p.cost.milliseconds;
    const double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cpu_start).count();
    last_cpu_ms_ = float(std::max(0.0, total - gpu_wait_ms));
}

void Viewer::handle_input(const FrameInput& in, Rect scene_area) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool keys = !io.WantCaptureKeyboard;
    if (keys) {
        if (in.pressed(Key::Tab)) settings_.ui_visible = !settings_.ui_visible;
        if (in.pressed(Key::F12)) screenshot_request_ = "";
        if (in.pressed(Key::F)) cameras_.fit(Fit::ThisAngle, settings_.camera_mode);
        if (in.pressed(Key::F5)) reload_all_programs(techniques_, pane_renderer_, messages_);
    }
    bool mouse = !io.WantCaptureMouse || dragging_wipe_;
    // The wipe divider: grab it within 6 pixels.
    if (mouse && settings_.layout == PaneLayout::Wipe && pane_renderer_.panes().size() >= 2) {
        const float divider = float(scene_area.x) + settings_.wipe_position * float(scene_area.width);
        const bool inside = scene_area.contains(in.mouse.x, in.mouse.y);
        if (!in.mouse_left) dragging_wipe_ = false;
        else if (inside && std::abs(in.mouse.x - divider) < 6.0f && in.mouse_delta == glm::vec2(0.0f)) dragging_wipe_ = true;
        if (dragging_wipe_) {
            settings_.wipe_position = std::clamp((in.mouse.x - float(scene_area.x)) / float(std::max(scene_area.width, 1)), 0.0f, 1.0f);
            mouse = false;
        }
    }
    cameras_.handle_input(in, scene_area, settings_.camera_mode, keys, mouse);
}

}  // namespace relief::viewer
