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

std::vector<glm::vec3> positions_of(const mesh::Mesh& m) {
    std::vector<glm::vec3> p;
    p.reserve(m.vertices.size());
    for (const mesh::Vertex& v : m.vertices) p.push_back(v.position);
    return p;
}

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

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
      side_panel_(
          SidePanel::State{.settings = settings_,
                           .values = values_,
                           .techniques = techniques_,
                           .mesh = mesh_,
                           .height = height_,
                           .normal = normal_,
                           .albedo = albedo_,
                           .orbit = orbit_,
                           .fly = fly_,
                           .arcball = arcball_,
                           .panes = pane_renderer_,
                           .frame_history = frame_history_,
                           .last_cpu_ms = last_cpu_ms_,
                           .messages = messages_,
                           .generator = generator_,
                           .bake = bake_,
                           .deterministic = options_.deterministic},
          SidePanel::Actions{.load_mesh = [this](const std::string& name) { load_mesh(name); },
                             .fit = [this](int which) { fit(which); },
                             .view_flags = [this] { return view_flags(); },
                             .panes_changed = [this] { rebuild_panes(); },
                             .scene_params_committed = [this] { scene_dirty_ = true; },
                             .load_map = [this](MapSlot slot, const std::string& path) { load_map(slot, path); },
                             .restore_scene_maps = [this] { restore_scene_maps(); },
                             .screenshot = [this] { screenshot_request_ = ""; },
                             .save_settings = [this] { save_settings_now(); },
                             .reload_shaders = [this] { reload_all_shaders(); }}) {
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
        if (!find_technique(id)) {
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
        initial_view_pending_ = true;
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

TechniquePane* Viewer::find_technique(const std::string& id) {
    for (auto& t : techniques_)
        if (t->id() == id) return t.get();
    return nullptr;
}

TechniquePane* Viewer::truth_technique() {
    for (auto& t : techniques_)
        if (t->info().is_ground_truth) return t.get();
    return nullptr;
}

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
    scene_radius_ = bounding_radius(positions_of(mesh_));
    mesh_y_range_ = glm::vec2(0.0f, 1.0f);
    if (!mesh_.vertices.empty()) {
        mesh_y_range_ = glm::vec2(mesh_.vertices[0].position.y);
        for (const mesh::Vertex& v : mesh_.vertices) mesh_y_range_ = glm::vec2(std::min(mesh_y_range_.x, v.position.y), std::max(mesh_y_range_.y, v.position.y));
    }
    orbit_ = OrbitCamera{};
    pending_fit_ = 2;  // at the next frame, when the panes' aspect is known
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
    if (user_maps_) inputs.maps = {height_.image, normal_.image, baked_object_normals_};
    inputs.maps.albedo = albedo_.image;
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
    if (!user_maps_) show_scene_maps();
    else if (!normal_.present())  // a height map alone (e.g. from the Height Maker): show the normals made from it
        set_map(MapSlot::Normal, maps::to_float(technique_scene_->tangent_normal_map()), "derived from the height map");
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
        if (TechniquePane* truth = truth_technique()) shown.push_back(truth);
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

void Viewer::show_scene_maps() {
    if (!technique_scene_) return;
    const int size = technique_scene_->heights().width;
    const std::string what = "scene: bricks " + std::to_string(size) + "x" + std::to_string(size) + ", " +
                             std::to_string(technique_scene_->height_bits()) + "-bit heights";
    set_map(MapSlot::Height, technique_scene_->heights(), what);
    set_map(MapSlot::Normal, maps::to_float(technique_scene_->tangent_normal_map()), what);
}

SceneMap& Viewer::map_slot(MapSlot kind) {
    switch (kind) {
        case MapSlot::Height: return height_;
        case MapSlot::Normal: return normal_;
        case MapSlot::Albedo: return albedo_;
    }
    return height_;
}

void Viewer::set_map(MapSlot kind, maps::ImageF image, std::string source) {
    if (kind != MapSlot::Albedo) baked_object_normals_ = maps::ImageF{};
    else scene_dirty_ = true;  // the technique panes shade with it (renderer::SceneMaps::albedo)
    SceneMap& slot = map_slot(kind);
    slot.texture = upload_map(image, kind, std::string("viewer.") + to_string(kind));
    slot.image = std::move(image);
    slot.source = std::move(source);
}

void Viewer::restore_scene_maps() {
    show_scene_maps();
    if (user_maps_) user_maps_ = false, scene_dirty_ = true;
    if (albedo_.present()) scene_dirty_ = true;
    albedo_ = SceneMap{};
    settings_.height_map.clear();
    settings_.normal_map.clear();
    settings_.albedo_map.clear();
}

void Viewer::load_map(MapSlot kind, const std::string& path) {
    try {
        maps::GreenAxis green = maps::GreenAxis::OpenGL;
        if (kind == MapSlot::Normal) {  // the file's green tag honoured as relief gen reads it (map_textures.h)
            set_map(kind, load_normal_map_image(path, {}, &green), path);
        } else {
            maps::LoadedImage img =
                maps::load_image(path, kind == MapSlot::Albedo ? maps::ColorSpace::Srgb : maps::ColorSpace::Linear);
            set_map(kind, std::move(img.image), path);
        }
        if (kind != MapSlot::Albedo) user_maps_ = scene_dirty_ = true;  // the panes follow (next frame)
        (kind == MapSlot::Height ? settings_.height_map : kind == MapSlot::Normal ? settings_.normal_map : settings_.albedo_map) = path;
        messages_.add(MessageLevel::Info,
                      "loaded " + path + " as the " + to_string(kind) + " map" +
                          (green == maps::GreenAxis::DirectX ? " (tagged DirectX: green flipped)" : ""));
    } catch (const Error& e) {
        messages_.add(MessageLevel::Error, e.what());
    }
}

void Viewer::open_file(const std::string& path) {
    if (is_model_path(path)) load_mesh(path);
    else if (is_image_path(path)) load_map(guess_map_kind(path), path);
    else
        messages_.add(
            MessageLevel::Error,
            path + ": not a model (obj, fbx, gltf, glb, ply, dae, stl) or image (png, jpg, tga, bmp, tif, exr)");
}

renderer::SceneView Viewer::scene_view() const {
    renderer::SceneView v = technique_scene_ ? technique_scene_->view() : renderer::SceneView{};
    switch (settings_.camera_mode) {
        case CameraMode::Orbit: v.camera = orbit_.camera(scene_radius_); break;
        case CameraMode::Arcball: v.camera = arcball_.camera(scene_radius_); break;
        case CameraMode::Fly: v.camera = fly_.camera(scene_radius_); break;
    }
    if (settings_.orthographic) {
        // Orbit and arcball keep the view size at their target; free fly shows the scene's diameter.
        const float d = settings_.camera_mode == CameraMode::Orbit     ? orbit_.distance
                        : settings_.camera_mode == CameraMode::Arcball ? arcball_.distance
                                                                       : scene_radius_ / std::tan(glm::radians(v.camera.fov_y_degrees) * 0.5f);
        make_orthographic(v.camera, d);
    }
    const glm::vec3 dir = light_direction(settings_.light.azimuth_degrees, settings_.light.elevation_degrees);
    v.light.direction = dir;
    v.light.is_point = settings_.light.point_light;
    v.light.position = dir * settings_.light.point_distance * scene_radius_;
    v.light.color = settings_.light.color;
    v.light.intensity = settings_.light.intensity;
    return v;
}

void Viewer::fit(int which) {
    if (mesh_.vertices.empty()) return;  // the first model is still loading
    const std::vector<glm::vec3> points = positions_of(mesh_);
    const float aspect = pane_aspect_;
    if (which == 2 && initial_view_pending_ && options_.view) {  // --view: its angles, and its distance if given
        orbit_.yaw_degrees = options_.view->yaw_degrees;
        orbit_.pitch_degrees = options_.view->pitch_degrees;
        fit_any_angle(orbit_, points, aspect);
        if (options_.view->distance) orbit_.distance = *options_.view->distance;
        initial_view_pending_ = false;
    } else if (which == 2 && settings_.camera_mode == CameraMode::Arcball) {
        orbit_ = orbit_from_arcball(arcball_);  // keep the arcball's direction (its roll is fitted away)
        fit_any_angle(orbit_, points, aspect);
    } else if (which == 0) {
        fit_from_above(orbit_, points, aspect);
    } else if (which == 1) {
        fit_front(orbit_, points, aspect);
    } else {
        fit_any_angle(orbit_, points, aspect);
    }
    fly_ = fly_from_orbit(orbit_);
    arcball_ = arcball_from_orbit(orbit_);
}

std::string Viewer::view_flags() const {
    if (settings_.camera_mode == CameraMode::Fly) return "";
    const OrbitCamera o = settings_.camera_mode == CameraMode::Orbit ? orbit_ : orbit_from_arcball(arcball_);
    return view_flags_text(o, settings_.orthographic, settings_.light.azimuth_degrees, settings_.light.elevation_degrees);
}

void Viewer::rebuild_panes() {
    std::vector<std::string> known;
    std::vector<TechniquePane*> sources;
    for (const std::string& id : settings_.panes) {
        TechniquePane* t = find_technique(id);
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

bool Viewer::busy() const { return generator_.running() || bake_.running() || jobs_.busy(); }

void Viewer::take_generator_result() {
    const maps::Map* r = generator_.result();
    if (!r || !generator_.send_to_scene) return;
    const auto encoded_normals = [](const maps::Map& m) {
        maps::ImageF out(m.image.width, m.image.height, 3);
        for (int y = 0; y < m.image.height; ++y)
            for (int x = 0; x < m.image.width; ++x)
                for (int c = 0; c < 3; ++c) out.at(x, y, c) = float(maps::encode_normal_component(m.image.at(x, y, c))) / 255.0f;
        return out;
    };
    const maps::Map& original = generator_.output()->original;
    if (r->kind == maps::MapKind::Normal && r->image.channels >= 3) {
        set_map(MapSlot::Normal, encoded_normals(*r), "map generator");
        if (original.kind == maps::MapKind::Height) set_map(MapSlot::Height, original.image, "map generator");
        user_maps_ = scene_dirty_ = true;
    } else if (r->kind == maps::MapKind::Height) {
        set_map(MapSlot::Height, r->image, "map generator");
        user_maps_ = scene_dirty_ = true;
    } else if (r->kind == maps::MapKind::Color) {
        set_map(MapSlot::Albedo, r->image, "map generator");
    }
}

void Viewer::apply_bake(const BakeOutput& r) {
    if (r.kind == BakeKind::HeightFromModel) {
        set_map(MapSlot::Height, height_with_neutral_misses(r.height), "height maker: " + file_name(r.low_name));
        normal_ = SceneMap{};  // the scene derives normals from the new heights (take_scene_result shows them)
        user_maps_ = scene_dirty_ = true;
        return;
    }
    const std::string source = "bake: " + file_name(r.high_path) + " onto " + file_name(r.low_name);
    if (!r.normals.height.empty()) {
        set_map(MapSlot::Height, normalised_bake_height(r.normals), source);
        user_maps_ = scene_dirty_ = true;
    }
    if (r.normal_space == bake::NormalSpace::Tangent) {
        set_map(MapSlot::Normal, encoded_normals(r.normals.normal), source);
        user_maps_ = scene_dirty_ = true;
    } else if (technique_scene_ && technique_scene_->mesh_info().uv_tiles == glm::vec2(1.0f)) {
        // The object-space map covers the UV range once: it goes to the object-space normal pane (objnormal).
        baked_object_normals_ = encoded_normals(r.normals.normal);
        user_maps_ = scene_dirty_ = true;
        messages_.add(MessageLevel::Info,
                      "bake: the object-space normals go to the object-space normal pane (objnormal)");
    } else {
        messages_.add(MessageLevel::Info,
                      "bake: object-space normals are not shown: this mesh's UVs repeat the maps, and an "
                      "object-space map must cover its UV range once; Save writes them");
    }
}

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
        take_generator_result();  // may mark the scene dirty: it is remade just below, in this frame
    }
    if (const BakeOutput* baked = bake_.collect()) apply_bake(*baked);  // may mark the scene dirty too
    take_model_result();                                                // so may a model that finished loading
    // The first frame shows the window at once; the scene (its maps; the object-space bake only when a pane
    // needs it) is prepared from the second on, in the background.
    const bool first_frame = frames_seen_ == 0;
    if (!first_frame) update_technique_scene();
    ++frames_seen_;
    if (const auto placed =
            place_panes(settings_.layout, int(pane_renderer_.panes().size()), scene_area, settings_.wipe_position);
        !placed.empty()) {
        pane_aspect_ = float(placed[0].render.width) / float(std::max(placed[0].render.height, 1));
    }
    if (pending_fit_ >= 0) {
        fit(pending_fit_);
        pending_fit_ = -1;
    }
    handle_input(in, scene_area);
    update_light(options_.deterministic ? 1.0 / 60.0 : in.dt_seconds);
    poll_hot_reload(clock_seconds_);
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
                          .scene_radius = scene_radius_,
                          .height = height_,
                          .normal = normal_,
                          .albedo = albedo_,
                          .truth = truth_technique(),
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
    if (!io.WantCaptureKeyboard) {
        if (in.pressed(Key::Tab)) settings_.ui_visible = !settings_.ui_visible;
        if (in.pressed(Key::F12)) screenshot_request_ = "";
        if (in.pressed(Key::F)) fit(2);
        if (in.pressed(Key::F5)) reload_all_shaders();
        if (settings_.camera_mode == CameraMode::Fly) {
            glm::vec3 move(0.0f);
            if (in.down(Key::W)) move.z += 1.0f;
            if (in.down(Key::S)) move.z -= 1.0f;
            if (in.down(Key::D)) move.x += 1.0f;
            if (in.down(Key::A)) move.x -= 1.0f;
            if (in.down(Key::E)) move.y += 1.0f;
            if (in.down(Key::Q)) move.y -= 1.0f;
            const float speed = scene_radius_ * (in.down(Key::Shift) ? 3.0f : 1.0f);
            fly_.move(move, speed, float(in.dt_seconds));
        }
    }
    if (io.WantCaptureMouse && !dragging_wipe_) return;
    const bool inside = scene_area.contains(in.mouse.x, in.mouse.y);
    // The wipe divider: grab it within 6 pixels.
    if (settings_.layout == PaneLayout::Wipe && pane_renderer_.panes().size() >= 2) {
        const float divider = float(scene_area.x) + settings_.wipe_position * float(scene_area.width);
        if (!in.mouse_left) dragging_wipe_ = false;
        else if (inside && std::abs(in.mouse.x - divider) < 6.0f && in.mouse_delta == glm::vec2(0.0f)) dragging_wipe_ = true;
        if (dragging_wipe_) {
            settings_.wipe_position = std::clamp((in.mouse.x - float(scene_area.x)) / float(std::max(scene_area.width, 1)), 0.0f, 1.0f);
            return;
        }
    }
    if (!inside) return;
    if (settings_.camera_mode == CameraMode::Orbit) {
        const bool pan = in.mouse_middle || (in.mouse_left && in.down(Key::Shift));
        if (pan) orbit_.pan(in.mouse_delta.x, in.mouse_delta.y, float(scene_area.height));
        else if (in.mouse_left) orbit_.rotate(in.mouse_delta.x, in.mouse_delta.y);
        if (in.wheel != 0.0f) orbit_.zoom(in.wheel);
    } else if (settings_.camera_mode == CameraMode::Arcball) {
        // The virtual sphere fills the scene area's shorter side, centred on it.
        const bool pan = in.mouse_middle || (in.mouse_left && in.down(Key::Shift));
        const glm::vec2 centre(float(scene_area.x) + 0.5f * float(scene_area.width), float(scene_area.y) + 0.5f * float(scene_area.height));
        const float radius = 0.5f * float(std::min(scene_area.width, scene_area.height));
        if (pan) arcball_.pan(in.mouse_delta.x, in.mouse_delta.y, float(scene_area.height));
        else if (in.mouse_left) arcball_.drag(in.mouse - in.mouse_delta, in.mouse, centre, radius);
        if (in.wheel != 0.0f) arcball_.zoom(in.wheel);
    } else {
        if (in.mouse_right || in.mouse_left) fly_.look(in.mouse_delta.x, in.mouse_delta.y);
        if (in.wheel != 0.0f) fly_.fov_y_degrees = std::clamp(fly_.fov_y_degrees - 2.0f * in.wheel, 10.0f, 100.0f);
    }
}

void Viewer::update_light(double dt) {
    if (!settings_.light.animate) return;
    settings_.light.azimuth_degrees = std::fmod(settings_.light.azimuth_degrees + float(dt) * settings_.light.animation_degrees_per_second + 540.0f, 360.0f) - 180.0f;
}

void Viewer::reload_all_shaders() {
    for (auto& t : techniques_)
        if (t->ready() || !t->error().empty()) t->rebuild();
    for (HotProgram* p : pane_renderer_.own_programs()) {
        if (!p->built()) continue;
        p->rebuild();
        if (!p->error().empty()) messages_.add(MessageLevel::Error, p->error());
    }
}

void Viewer::poll_hot_reload(double now) {
    if (now < next_reload_check_) return;
    next_reload_check_ = now + kReloadCheckSeconds;
    for (auto& t : techniques_) {
        const std::string before = t->error();
        if (!t->reload_if_changed()) continue;
        if (!t->error().empty()) {
            if (t->error() != before) messages_.add(MessageLevel::Error, t->error());
        } else {
            messages_.add(MessageLevel::Info, t->info().display_name + ": shaders reloaded");
        }
    }
    for (HotProgram* p : pane_renderer_.own_programs()) {
        const std::string before = p->error();
        if (!p->reload_if_changed()) continue;
        if (!p->error().empty()) {
            if (p->error() != before) messages_.add(MessageLevel::Error, p->error());
        } else {
            messages_.add(MessageLevel::Info, p->desc().label + ": shaders reloaded");
        }
    }
}

}  // namespace relief::viewer
