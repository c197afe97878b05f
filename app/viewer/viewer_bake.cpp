// SPDX-License-Identifier: MIT
// The Bake panel: a high-poly -> low-poly normal bake onto the current scene mesh (bake::bake_maps) and the
// seed's Height Maker on the current model, both as background jobs with a progress bar and Cancel. A
// finished bake's maps go to the panes the way a loaded map does; Save writes them to PNG (atomically).
#include "app/viewer/viewer.h"

#include "app/viewer/param_controls.h"
#include "core/error.h"
#include "maps/image_io.h"

#include <imgui.h>

#include <cstdio>
#include <filesystem>

namespace relief::viewer {

namespace {

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

/// "relief bake normals --samples ...": where the same setting is a flag.
ParamHint bake_flag_hint(const std::string& mode) {
    return [mode](const ParamSpec& spec) { return "relief bake " + mode + " --" + spec.key + " ..."; };
}

}  // namespace

void Viewer::start_bake(const BakeRequest& panel_request) {
    BakeRequest request = panel_request;
    request.mesh_loader = options_.mesh_loader;
    request.load_options.allow_files_outside_folder = options_.allow_files_outside_folder;
    if (bake_in_progress()) {
        add_message(MessageLevel::Error, "bake: one is already running (cancel it first)");
        return;
    }
    if (const std::string problem = check_bake_request(request, mesh_); !problem.empty()) {
        add_message(MessageLevel::Error, problem);
        return;
    }
    const auto low = std::make_shared<const mesh::Mesh>(mesh_);
    const std::function<void(const std::string&)> hook = options_.job_hook;
    const bool normals = request.kind == BakeKind::Normals;
    const std::string low_name = settings_.mesh;  // the scene may change meanwhile; the result names what it used
    bake_job_.start(normals ? "normal bake" : "height from model", [request, low, low_name, hook](JobControl& control) {
        if (hook) hook("bake");
        BakeOutput out = run_bake(request, *low, control);
        out.low_name = low_name;
        return out;
    });
    if (normals) {
        add_message(MessageLevel::Info, "bake started: " + request.high_path + " onto " + settings_.mesh + " at " +
                                            size_text(request.settings.width, request.settings.height));
    } else {
        add_message(MessageLevel::Info, "height from " + settings_.mesh + " started at " +
                                            size_text(request.height_resolution, request.height_resolution));
    }
}

void Viewer::cancel_bake() { bake_job_.cancel(); }

void Viewer::take_bake_result() {
    std::string error;
    std::unique_ptr<BakeOutput> r = bake_job_.take_result(&error);
    if (!r) {
        if (error.empty()) add_message(MessageLevel::Info, "bake cancelled: the maps are as they were");
        else add_message(MessageLevel::Error, error);
        return;
    }
    if (r->kind == BakeKind::Normals) {
        const bake::MapBakeReport& report = r->normals.report;
        const std::string source = "bake: " + file_name(r->high_path) + " onto " + file_name(r->low_name);
        add_message(MessageLevel::Info, "baked " + r->high_path + " (" + r->high_summary + ") onto " + r->low_name + ": " +
                                            report.summary());
        for (const std::string& w : report.warnings) add_message(MessageLevel::Warning, "bake: " + w);
        if (!r->normals.height.empty()) {
            set_map(MapSlot::Height, normalised_bake_height(r->normals), source);
            user_maps_ = scene_dirty_ = true;
        }
        if (r->normal_space == bake::NormalSpace::Tangent) {
            set_map(MapSlot::Normal, encoded_normals(r->normals.normal), source);
            user_maps_ = scene_dirty_ = true;
        } else if (technique_scene_ && technique_scene_->mesh_info().uv_tiles == glm::vec2(1.0f)) {
            // The object-space map covers the UV range once: it goes to the object-space normal pane (objnormal).
            baked_object_normals_ = encoded_normals(r->normals.normal);
            user_maps_ = scene_dirty_ = true;
            add_message(MessageLevel::Info, "bake: the object-space normals go to the object-space normal pane (objnormal)");
        } else {
            add_message(MessageLevel::Info, "bake: object-space normals are not shown: this mesh's UVs repeat the maps, and an "
                                            "object-space map must cover its UV range once; Save writes them");
        }
    } else {
        const int n = r->height.height.width;
        set_map(MapSlot::Height, height_with_neutral_misses(r->height), "height maker: " + file_name(r->low_name));
        normal_ = SceneMap{};  // the scene derives normals from the new heights (take_scene_result shows them)
        user_maps_ = scene_dirty_ = true;
        add_message(MessageLevel::Info, "height from " + r->low_name + ": " + size_text(n, n) + ", " +
                                            std::to_string(r->height.hit_count()) + " pixels hit the model");
    }
    last_bake_ = std::move(r);
}

bool Viewer::save_bake(const std::string& path) {
    try {
        if (!last_bake_) throw Error("bake: nothing baked yet");
        const std::filesystem::path p(path);
        if (p.extension() != ".png") throw Error(path + ": the bake saves PNG files (end the name in .png)");
        std::string written = path;
        if (last_bake_->kind == BakeKind::Normals) {
            maps::save_png(path, encoded_normals8(last_bake_->normals.normal));
            if (!last_bake_->normals.height.empty()) {
                const std::string height_path = (p.parent_path() / (p.stem().string() + "_height.png")).string();
                maps::save_png16(height_path, maps::to_16bit(normalised_bake_height(last_bake_->normals)));
                written += " and " + height_path;
            }
        } else {
            maps::save_png16(path, bake::quantise_height16(last_bake_->height));
        }
        add_message(MessageLevel::Info, "saved " + written);
        return true;
    } catch (const Error& e) {
        add_message(MessageLevel::Error, e.what());
        return false;
    }
}

void Viewer::draw_bake_section() {
    const bool scroll_here = open_bake_section_;
    if (scroll_here) ImGui::SetNextItemOpen(true);
    open_bake_section_ = false;
    if (!ImGui::CollapsingHeader("Bake")) return;
    if (scroll_here) ImGui::SetScrollHereY(0.0f);
    BakeRequest& r = bake_request_;
    int kind = int(r.kind);
    ImGui::RadioButton("High -> low normals", &kind, int(BakeKind::Normals));
    ImGui::SameLine();
    ImGui::RadioButton("Height from model", &kind, int(BakeKind::HeightFromModel));
    r.kind = BakeKind(kind);
    ImGui::PushItemWidth(170.0f);
    if (r.kind == BakeKind::Normals) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("Low-poly: the current mesh (%s)%s. High-poly: a model file.", file_name(settings_.mesh).c_str(),
                            mesh_.has_uvs ? "" : ", which has NO UVs");
        ImGui::PopTextWrapPos();
        if (ImGui::InputTextWithHint("##high", "high-poly model path", bake_high_input_, sizeof bake_high_input_))
            r.high_path = bake_high_input_;
        ImGui::Checkbox("Drop sets the high-poly", &drop_sets_high_poly_);
        help_marker("Ticked: the next model dropped on the window becomes the high-poly instead of the scene mesh.");
        // The settings' widgets come from their declarations (bake::map_bake_params, the CLI's flags too); the
        // viewer does not bake AO, so its two settings are left out.
        ParamValues values("bake", bake::map_bake_params());
        try {
            values = bake::map_bake_values(r.settings);
        } catch (const Error&) {
            // Settings set outside the panel and out of range: shown at the defaults (start_bake reports them).
        }
        if (draw_param_controls(values, bake_flag_hint("normals"), {"ao-rays", "ao-distance"}).changed)
            bake::apply_map_bake_values(values, r.settings);
        ImGui::Checkbox("Also bake height", &r.settings.bake_height);
    } else {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("The seed's Height Maker: the current mesh (%s) seen orthographically, fitted to its bounds, by ray "
                            "casting. The result replaces the height map of the panes.", file_name(settings_.mesh).c_str());
        ImGui::PopTextWrapPos();
        // Only `resolution` of `relief bake height`'s settings applies here (ray casting, 16-bit).
        ParamValues values("height", {*find_param(bake::height_bake_params(), "resolution")});
        try {
            values.set("resolution", r.height_resolution);
        } catch (const Error&) {
        }
        if (draw_param_controls(values, bake_flag_hint("height")).changed) r.height_resolution = values.get_int("resolution");
        int dir = r.height_direction.y < -0.5f ? 0 : 1;
        ImGui::RadioButton("From above", &dir, 0);
        ImGui::SameLine();
        ImGui::RadioButton("From the front", &dir, 1);
        r.height_direction = dir == 0 ? glm::vec3(0, -1, 0) : glm::vec3(0, 0, -1);
    }
    ImGui::PopItemWidth();
    if (bake_in_progress()) {
        ImGui::ProgressBar(bake_job_.progress(), ImVec2(170.0f, 0.0f), bake_job_.label().c_str());
        ImGui::SameLine();
        if (ImGui::Button("Cancel##bake")) cancel_bake();
    } else if (ImGui::Button("Bake##start")) {  // "##": the section header is "Bake" too
        start_bake(r);
    }
    const bool can_save = last_bake_ != nullptr;
    if (!can_save) ImGui::BeginDisabled();
    ImGui::SetNextItemWidth(170.0f);
    ImGui::InputTextWithHint("##bake_save", "out.png", bake_save_input_, sizeof bake_save_input_);
    ImGui::SameLine();
    if (ImGui::Button("Save##bake")) save_bake(bake_save_input_);
    if (!can_save) ImGui::EndDisabled();
}

}  // namespace relief::viewer
