// SPDX-License-Identifier: MIT
#include "app/viewer/viewer.h"

#include "app/viewer/default_maps.h"
#include "app/viewer/viewer_programs.h"
#include "core/error.h"
#include "maps/image_io.h"
#include "mesh/primitives.h"
#include "renderer/basic_scene.h"
#include "renderer/gl_context.h"
#include "renderer/pipeline_state.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace relief::viewer {

namespace {

constexpr double kReloadCheckSeconds = 0.5;
constexpr float kPanelWidth = 370.0f;
constexpr int kDefaultMapSize = 512;

std::vector<glm::vec3> positions_of(const mesh::Mesh& m) {
    std::vector<glm::vec3> p;
    p.reserve(m.vertices.size());
    for (const mesh::Vertex& v : m.vertices) p.push_back(v.position);
    return p;
}

}  // namespace

std::vector<std::string> default_pane_ids(const std::vector<std::unique_ptr<PaneSource>>& sources) {
    std::vector<std::string> ids;
    for (const auto& s : sources) {
        if (ids.size() >= 4) break;
        ids.push_back(s->id());
    }
    return ids;
}

Viewer::Viewer(ViewerOptions options, const renderer::ShaderLibrary& library)
    : options_(std::move(options)), library_(library) {
    std::string warning;
    if (!options_.settings_path.empty()) settings_ = load_settings(options_.settings_path, &warning);
    if (!warning.empty()) add_message(MessageLevel::Warning, warning);
    if (options_.layout) settings_.layout = *options_.layout;
    if (!options_.panes.empty()) settings_.panes = options_.panes;

    sources_ = make_basic_pane_sources(library_);
    // Built on first use: most sessions never open most debug views.
    for (const renderer::ProgramDesc& d : debug_surface_programs()) debug_programs_.emplace_back(library_, d, true);
    lines_program_ = HotProgram(library_, debug_lines_program(), true);
    solid_program_ = HotProgram(library_, wireframe_program(), true);
    heat_program_ = HotProgram(library_, heat_map_program(), true);
    empty_vao_ = renderer::gl::create_vertex_array("viewer.empty");

    // Command-line pane ids and --set overrides are checked strictly (a typo is a one-line error);
    // the ones remembered in the settings file only produce a message.
    const auto find_source = [this](const std::string& id) -> PaneSource* {
        for (auto& s : sources_)
            if (s->id() == id) return s.get();
        return nullptr;
    };
    for (const std::string& id : options_.panes) {
        if (!find_source(id)) {
            std::string valid;
            for (auto& s : sources_) valid += (valid.empty() ? "" : ", ") + s->id();
            throw Error("--pane: unknown pane '" + id + "' (valid: " + valid + ")");
        }
    }
    const auto apply_parameter = [&](const std::string& assignment, bool strict) {
        const size_t eq = assignment.find('=');
        const std::string lhs = assignment.substr(0, eq);
        const size_t dot = lhs.rfind('.');
        PaneSource* s = dot == std::string::npos ? nullptr : find_source(lhs.substr(0, dot));
        try {
            if (eq == std::string::npos || !s) throw Error("--set: '" + assignment + "' is not TECHNIQUE.KEY=VALUE with a known technique");
            s->set_parameter(lhs.substr(dot + 1), assignment.substr(eq + 1));
        } catch (const Error& e) {
            if (strict) throw;
            add_message(MessageLevel::Warning, std::string("settings: ") + e.what());
        }
    };
    for (const auto& [key, value] : settings_.parameters) apply_parameter(key + "=" + value, false);
    for (const std::string& a : options_.parameter_overrides) apply_parameter(a, true);

    std::vector<std::string> kept;
    for (const std::string& id : settings_.panes)
        if (find_source(id)) kept.push_back(id);
    settings_.panes = kept.empty() ? default_pane_ids(sources_) : kept;
    rebuild_panes();

    load_mesh(options_.mesh.value_or(settings_.mesh));
    make_default_maps();
    const auto map_path = [](const std::optional<std::string>& cli, const std::string& remembered) {
        return cli ? *cli : remembered;
    };
    if (const std::string p = map_path(options_.height_map, settings_.height_map); !p.empty()) load_map(MapKind::Height, p);
    if (const std::string p = map_path(options_.normal_map, settings_.normal_map); !p.empty()) load_map(MapKind::Normal, p);
    if (const std::string p = map_path(options_.albedo_map, settings_.albedo_map); !p.empty()) load_map(MapKind::Albedo, p);

    fly_ = fly_from_orbit(orbit_);
    timer_queries_trustworthy_ = renderer::query_gl_info().timer_queries_trustworthy;
}

Viewer::~Viewer() = default;

// ---------------------------------------------------------------------------------------------------------------------
// Scene

void Viewer::load_mesh(const std::string& name_or_path) {
    try {
        mesh::Mesh m;
        const std::vector<std::string> builtins = mesh::builtin_mesh_names();
        if (std::find(builtins.begin(), builtins.end(), name_or_path) != builtins.end()) {
            m = mesh::make_builtin(name_or_path);
        } else if (is_model_path(name_or_path)) {
            if (!std::filesystem::exists(name_or_path)) throw file_error(name_or_path, "file not found");
            throw file_error(name_or_path, "loading model files needs mesh/mesh_io (issue 5), not in this build yet");
        } else {
            throw Error("mesh: '" + name_or_path + "' is neither a built-in mesh (plane, sphere, cube, torus) nor a model file");
        }
        mesh_ = std::move(m);
        gpu_mesh_ = renderer::GpuMesh(mesh_);
        settings_.mesh = name_or_path;
        const std::vector<glm::vec3> points = positions_of(mesh_);
        scene_radius_ = bounding_radius(points);
        orbit_ = OrbitCamera{};
        pending_fit_ = 2;  // at the first frame, when the panes' aspect is known
    } catch (const Error& e) {
        add_message(MessageLevel::Error, e.what());
        if (!gpu_mesh_) load_mesh("sphere");
    }
}

SceneMap& Viewer::map_slot(MapKind kind) {
    switch (kind) {
        case MapKind::Height: return height_;
        case MapKind::Normal: return normal_;
        case MapKind::Albedo: return albedo_;
    }
    return height_;
}

void Viewer::set_map(MapKind kind, maps::ImageF image, std::string source) {
    SceneMap& slot = map_slot(kind);
    slot.texture = upload_map(image, kind, std::string("viewer.") + to_string(kind));
    slot.image = std::move(image);
    slot.source = std::move(source);
}

void Viewer::make_default_maps() {
    DefaultMaps d = viewer::make_default_maps(kDefaultMapSize);
    set_map(MapKind::Height, std::move(d.height), d.description);
    set_map(MapKind::Normal, std::move(d.normal), d.description);
}

void Viewer::load_map(MapKind kind, const std::string& path) {
    try {
        maps::LoadedImage img = maps::load_image(path, kind == MapKind::Albedo ? maps::ColorSpace::Srgb : maps::ColorSpace::Linear);
        set_map(kind, std::move(img.image), path);
        (kind == MapKind::Height ? settings_.height_map : kind == MapKind::Normal ? settings_.normal_map : settings_.albedo_map) = path;
        add_message(MessageLevel::Info, "loaded " + path + " as the " + to_string(kind) + " map");
    } catch (const Error& e) {
        add_message(MessageLevel::Error, e.what());
    }
}

void Viewer::open_file(const std::string& path) {
    if (is_model_path(path)) load_mesh(path);
    else if (is_image_path(path)) load_map(guess_map_kind(path), path);
    else add_message(MessageLevel::Error, path + ": not a model (obj, fbx, gltf, glb, ply, dae, stl) or image (png, jpg, tga, bmp)");
}

renderer::SceneView Viewer::scene_view(float aspect) const {
    (void)aspect;
    renderer::SceneView v;
    v.camera = settings_.camera_mode == CameraMode::Orbit ? orbit_.camera(scene_radius_) : fly_.camera(scene_radius_);
    const float az = glm::radians(settings_.light.azimuth_degrees), el = glm::radians(settings_.light.elevation_degrees);
    const glm::vec3 dir(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
    v.light.direction = glm::normalize(dir);
    v.light.is_point = settings_.light.point_light;
    v.light.position = dir * settings_.light.point_distance * scene_radius_;
    v.light.color = settings_.light.color;
    v.light.intensity = settings_.light.intensity;
    v.height_scale = 0.06f * scene_radius_;
    return v;
}

void Viewer::fit(int which) {
    const std::vector<glm::vec3> points = positions_of(mesh_);
    const float aspect = pane_aspect_;
    if (which == 0) fit_from_above(orbit_, points, aspect);
    else if (which == 1) fit_front(orbit_, points, aspect);
    else fit_any_angle(orbit_, points, aspect);
    fly_ = fly_from_orbit(orbit_);
}

void Viewer::rebuild_panes() {
    panes_.clear();
    std::vector<std::string> known;
    for (const std::string& id : settings_.panes) {
        for (auto& s : sources_) {
            if (s->id() == id) {
                Pane p;
                p.source = s.get();
                panes_.push_back(std::move(p));
                known.push_back(id);
            }
        }
    }
    settings_.panes = known;
}

std::vector<std::string> Viewer::pane_ids() const {
    std::vector<std::string> ids;
    for (const Pane& p : panes_) ids.push_back(p.source->id());
    return ids;
}

bool Viewer::busy() const { return false; }

void Viewer::add_message(MessageLevel level, std::string text) {
    if (level != MessageLevel::Info) std::fprintf(stderr, "relief view: %s\n", text.c_str());
    messages_.push_back({level, std::move(text), clock_seconds_});
    while (messages_.size() > 50) messages_.pop_front();
}

std::optional<std::string> Viewer::take_screenshot_request() {
    std::optional<std::string> r = std::move(screenshot_request_);
    screenshot_request_.reset();
    return r;
}

void Viewer::report_screenshot(const std::string& path, const std::string& error) {
    if (error.empty()) add_message(MessageLevel::Info, "saved screenshot " + path);
    else add_message(MessageLevel::Error, error);
}

void Viewer::save_settings_now() {
    if (options_.settings_path.empty()) return;
    settings_.parameters.clear();
    for (auto& s : sources_)
        for (const auto& [k, v] : s->parameter_values()) settings_.parameters[s->id() + "." + k] = v;
    try {
        save_settings(options_.settings_path, settings_);
    } catch (const Error& e) {
        add_message(MessageLevel::Error, e.what());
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
    if (in.framebuffer_width <= 0 || in.framebuffer_height <= 0) return;  // minimised: draw nothing

    settings_.window_width = in.framebuffer_width;
    settings_.window_height = in.framebuffer_height;
    const int panel = settings_.ui_visible ? int(std::min(kPanelWidth, 0.5f * float(in.framebuffer_width))) : 0;
    const Rect scene_area{panel, 0, in.framebuffer_width - panel, in.framebuffer_height};

    for (const std::string& f : in.dropped_files) open_file(f);
    if (pane_ids() != settings_.panes) rebuild_panes();
    if (const auto placed = place_panes(settings_.layout, int(panes_.size()), scene_area, settings_.wipe_position); !placed.empty()) {
        pane_aspect_ = float(placed[0].render.width) / float(std::max(placed[0].render.height, 1));
    }
    if (pending_fit_ >= 0) {
        fit(pending_fit_);
        pending_fit_ = -1;
    }
    handle_input(in, scene_area);
    update_light(options_.deterministic ? 1.0 / 60.0 : in.dt_seconds);
    poll_hot_reload(clock_seconds_);
    draw_ui(in, scene_area);

    double gpu_wait_ms = 0.0;
    render_scene(in, scene_area);
    draw_overlay_ui(scene_area);  // after rendering, so labels show this frame's costs
    for (const Pane& p : panes_) gpu_wait_ms += p.cost.valid ? p.cost.milliseconds : 0.0;
    const double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cpu_start).count();
    last_cpu_ms_ = float(std::max(0.0, total - (settings_.precise_pane_timing ? gpu_wait_ms : 0.0)));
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
    if (settings_.layout == PaneLayout::Wipe && panes_.size() >= 2) {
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
    for (auto& s : sources_) s->reload_changed_shaders();
    std::vector<HotProgram*> own{&lines_program_, &solid_program_, &heat_program_};
    for (HotProgram& p : debug_programs_) own.push_back(&p);
    for (HotProgram* p : own) {
        if (!p->built()) continue;
        p->rebuild();
        if (!p->error().empty()) add_message(MessageLevel::Error, p->error());
    }
}

void Viewer::poll_hot_reload(double now) {
    if (now < next_reload_check_) return;
    next_reload_check_ = now + kReloadCheckSeconds;
    for (auto& s : sources_) {
        const std::string before = s->error();
        s->reload_changed_shaders();
        if (s->error() != before && !s->error().empty()) add_message(MessageLevel::Error, s->error());
        else if (s->error() != before) add_message(MessageLevel::Info, s->name() + ": shaders reloaded");
    }
    std::vector<HotProgram*> own{&lines_program_, &solid_program_, &heat_program_};
    for (HotProgram& p : debug_programs_) own.push_back(&p);
    for (HotProgram* p : own) {
        const std::string before = p->error();
        if (p->reload_if_changed()) {
            if (!p->error().empty()) {
                if (p->error() != before) add_message(MessageLevel::Error, p->error());
            } else {
                add_message(MessageLevel::Info, p->desc().label + ": shaders reloaded");
            }
        }
    }
}

void Viewer::render_scene(const FrameInput& in, Rect scene_area) {
    glBindFramebuffer(GL_FRAMEBUFFER, in.output_framebuffer);
    glViewport(0, 0, in.framebuffer_width, in.framebuffer_height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.11f, 0.11f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const std::vector<PanePlacement> placements = place_panes(settings_.layout, int(panes_.size()), scene_area, settings_.wipe_position);
    last_triangles_ = 0;
    for (size_t i = 0; i < placements.size(); ++i) {
        Pane& pane = panes_[i];
        const Rect& r = placements[i].render;
        if (r.empty()) continue;
        const renderer::SceneView view = scene_view(float(r.width) / float(r.height));
        render_pane(pane, r, view);
        last_triangles_ += pane.triangles;
        const Rect& vis = placements[i].visible;
        if (vis.empty()) continue;
        const int sx = vis.x - r.x, sy = r.height - (vis.y - r.y) - vis.height;
        const int dy = in.framebuffer_height - (vis.y + vis.height);
        glBlitNamedFramebuffer(pane.target.framebuffer(), in.output_framebuffer, sx, sy, sx + vis.width, sy + vis.height, vis.x, dy,
                               vis.x + vis.width, dy + vis.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, in.output_framebuffer);
    glViewport(0, 0, in.framebuffer_width, in.framebuffer_height);
    renderer::apply(renderer::PipelineState{.depth_test = false, .cull_back_faces = false});
}

void Viewer::render_pane(Pane& pane, const Rect& rect, const renderer::SceneView& view) {
    if (pane.target.width() != rect.width || pane.target.height() != rect.height) {
        pane.target = renderer::RenderTarget(rect.width, rect.height, "viewer.pane." + pane.source->id());
    }
    pane.target.bind();
    renderer::apply(renderer::PipelineState{});
    glClearColor(renderer::kBackgroundSrgb, renderer::kBackgroundSrgb, renderer::kBackgroundSrgb, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    uniforms_.upload(renderer::make_frame_uniforms(view, rect.width, rect.height),
                     renderer::make_object_uniforms(view, albedo_.present()));
    uniforms_.bind();
    glBindTextureUnit(RELIEF_TEX_HEIGHT, height_.texture.id());
    glBindTextureUnit(RELIEF_TEX_NORMAL, normal_.texture.id());
    glBindTextureUnit(RELIEF_TEX_ALBEDO, albedo_.texture.id());
    const PaneDrawContext context{view, mesh_, gpu_mesh_, height_.texture.id(), normal_.texture.id(), albedo_.texture.id(),
                                  rect.width, rect.height};
    const bool precise = settings_.precise_pane_timing;
    if (precise) glFinish();
    const auto t0 = std::chrono::steady_clock::now();
    if (settings_.debug_view == DebugView::Off) pane.source->draw(context);
    else draw_debug_view(context);
    draw_overlays(context);
    if (precise) glFinish();
    pane.cost.add(float(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()));
    pane.cost_source = precise ? "CPU clock + glFinish" : "CPU submit only";
    pane.triangles = settings_.debug_view == DebugView::Off ? pane.source->triangles(context) : mesh_.triangle_count();
}

void Viewer::draw_debug_view(const PaneDrawContext& c) {
    HotProgram& program = debug_programs_[size_t(int(settings_.debug_view) - 1)];
    if (!program.ensure_built()) return;
    renderer::apply(renderer::PipelineState{});
    glUseProgram(program.id());
    c.gpu_mesh.draw();
    glUseProgram(0);
}

void Viewer::draw_overlays(const PaneDrawContext& c) {
    if (settings_.wireframe && solid_program_.ensure_built()) {
        renderer::apply(renderer::PipelineState{.depth_write = false, .wireframe = true});
        glDepthFunc(GL_LEQUAL);
        glEnable(GL_POLYGON_OFFSET_LINE);
        glPolygonOffset(-1.0f, -1.0f);
        glUseProgram(solid_program_.id());
        glProgramUniform4f(solid_program_.id(), 0, 0.95f, 0.85f, 0.25f, 1.0f);
        c.gpu_mesh.draw();
        glDisable(GL_POLYGON_OFFSET_LINE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    const bool tbn = settings_.debug_view == DebugView::TbnBasis;
    const int mask = (settings_.show_normals || tbn ? 1 : 0) | (settings_.show_tangents || tbn ? 2 : 0) |
                     (settings_.show_bitangents || tbn ? 4 : 0);
    if (mask && lines_program_.ensure_built()) {
        renderer::apply(renderer::PipelineState{.cull_back_faces = false});
        glUseProgram(lines_program_.id());
        glProgramUniform1i(lines_program_.id(), 0, mask);
        glProgramUniform1f(lines_program_.id(), 1, settings_.debug_line_length * scene_radius_);
        c.gpu_mesh.draw(GL_POINTS);
    }
    glUseProgram(0);
}

}  // namespace relief::viewer
