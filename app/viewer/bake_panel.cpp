// SPDX-License-Identifier: MIT
#include "app/viewer/bake_panel.h"

#include "app/viewer/map_textures.h"
#include "app/viewer/param_controls.h"
#include "core/atomic_file.h"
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

BakePanel::BakePanel(Context context) : context_(std::move(context)) {}

void BakePanel::set_high_poly(const std::string& path) {
    request_.high_path = path;
    std::snprintf(high_input_, sizeof high_input_, "%s", path.c_str());
}

bool BakePanel::take_dropped_file(const std::string& path) {
    if (!drop_sets_high_poly_ || !is_model_path(path)) return false;
    set_high_poly(path);
    drop_sets_high_poly_ = false;
    context_.messages.add(MessageLevel::Info, "bake: high-poly set to " + path);
    return true;
}

void BakePanel::start(const BakeRequest& panel_request) {
    BakeRequest request = panel_request;
    request.mesh_loader = context_.mesh_loader;
    request.load_options.allow_files_outside_folder = context_.allow_files_outside_folder;
    MessageLog& messages = context_.messages;
    if (in_progress()) {
        messages.add(MessageLevel::Error, "bake: one is already running (cancel it first)");
        return;
    }
    if (const std::string problem = check_bake_request(request, context_.low_poly); !problem.empty()) {
        messages.add(MessageLevel::Error, problem);
        return;
    }
    const auto low = std::make_shared<const mesh::Mesh>(context_.low_poly);
    const std::function<void(const std::string&)> hook = context_.job_hook;
    const bool normals = request.kind == BakeKind::Normals;
    const std::string low_name =
        context_.low_poly_name;  // the scene may change meanwhile; the result names what it used
    job_.start(normals ? "normal bake" : "height from model", [request, low, low_name, hook](JobControl& control) {
        if (hook) hook("bake");
        BakeOutput out = run_bake(request, *low, control);
        out.low_name = low_name;
        return out;
    });
    if (normals) {
        messages.add(MessageLevel::Info, "bake started: " + request.high_path + " onto " + file_name(low_name) +
                                             " at " + size_text(request.settings.width, request.settings.height));
    } else {
        messages.add(MessageLevel::Info, "height from " + low_name + " started at " +
                                             size_text(request.height_resolution, request.height_resolution));
    }
}

const BakeOutput* BakePanel::collect() {
    if (!job_.done()) return nullptr;
    MessageLog& messages = context_.messages;
    std::string error;
    std::unique_ptr<BakeOutput> r = job_.take_result(&error);
    if (!r) {
        if (error.empty()) messages.add(MessageLevel::Info, "bake cancelled: the maps are as they were");
        else messages.add(MessageLevel::Error, error);
        return nullptr;
    }
    if (r->kind == BakeKind::Normals) {
        messages.add(MessageLevel::Info, "baked " + r->high_path + " (" + r->high_summary + ") onto " + r->low_name +
                                             ": " + r->normals.report.summary());
        for (const std::string& w : r->normals.report.warnings) messages.add(MessageLevel::Warning, "bake: " + w);
    } else {
        const int n = r->height.height.width;
        messages.add(MessageLevel::Info, "height from " + r->low_name + ": " + size_text(n, n) + ", " +
                                             std::to_string(r->height.hit_count()) + " pixels hit the model");
    }
    last_ = std::move(r);
    return last_.get();
}

bool BakePanel::save(const std::string& path) {
    try {
        if (!last_) throw Error("bake: nothing baked yet");
        const std::filesystem::path p(path);
        if (p.extension() != ".png") throw Error(path + ": the bake saves PNG files (end the name in .png)");
        const BakeOutput& bake = *last_;
        std::string written = path;
        // The normals and their height are one result: both go to temporaries and are renamed only when both
        // are complete, so a failing write leaves neither (and no earlier pair half replaced).
        AtomicFileSet outputs;
        if (bake.kind == BakeKind::Normals) {
            outputs.add(path, [&bake](const std::string& temp) {
                maps::save_png(temp, encoded_normals8(bake.normals.normal));
            });
            if (!bake.normals.height.empty()) {
                const std::string height_path = (p.parent_path() / (p.stem().string() + "_height.png")).string();
                outputs.add(height_path, [&bake](const std::string& temp) {
                    maps::save_png16(temp, maps::to_16bit(normalised_bake_height(bake.normals)));
                });
                written += " and " + height_path;
            }
        } else {
            outputs.add(path, [&bake](const std::string& temp) {
                maps::save_png16(temp, bake::quantise_height16(bake.height));
            });
        }
        outputs.commit();
        context_.messages.add(MessageLevel::Info, "saved " + written);
        return true;
    } catch (const Error& e) {
        context_.messages.add(MessageLevel::Error, e.what());
        return false;
    }
}

void BakePanel::draw() {
    const bool scroll_here = open_section_;
    if (scroll_here) ImGui::SetNextItemOpen(true);
    open_section_ = false;
    if (!ImGui::CollapsingHeader("Bake")) return;
    if (scroll_here) ImGui::SetScrollHereY(0.0f);
    BakeRequest& r = request_;
    int kind = int(r.kind);
    ImGui::RadioButton("High -> low normals", &kind, int(BakeKind::Normals));
    ImGui::SameLine();
    ImGui::RadioButton("Height from model", &kind, int(BakeKind::HeightFromModel));
    r.kind = BakeKind(kind);
    ImGui::PushItemWidth(170.0f);
    if (r.kind == BakeKind::Normals) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("Low-poly: the current mesh (%s)%s. High-poly: a model file.",
                            file_name(context_.low_poly_name).c_str(),
                            context_.low_poly.has_uvs ? "" : ", which has NO UVs");
        ImGui::PopTextWrapPos();
        if (ImGui::InputTextWithHint("##high", "high-poly model path", high_input_, sizeof high_input_))
            r.high_path = high_input_;
        ImGui::Checkbox("Drop sets the high-poly", &drop_sets_high_poly_);
        help_marker("Ticked: the next model dropped on the window becomes the high-poly instead of the scene mesh.");
        // The settings' widgets come from their declarations (bake::map_bake_params, the CLI's flags too); the
        // viewer does not bake AO, so its two settings are left out.
        ParamValues values("bake", bake::map_bake_params());
        try {
            values = bake::map_bake_values(r.settings);
        } catch (const Error&) {
            // Settings set outside the panel and out of range: shown at the defaults (start() reports them).
        }
        if (draw_param_controls(values, bake_flag_hint("normals"), {"ao-rays", "ao-distance"}).changed)
            bake::apply_map_bake_values(values, r.settings);
        ImGui::Checkbox("Also bake height", &r.settings.bake_height);
    } else {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled(
            "The seed's Height Maker: the current mesh (%s) seen orthographically, fitted to its bounds, by ray "
            "casting. The result replaces the height map of the panes.",
            file_name(context_.low_poly_name).c_str());
        ImGui::PopTextWrapPos();
        // Only `resolution` of `relief bake height`'s settings applies here (ray casting, 16-bit).
        ParamValues values("height", {*find_param(bake::height_bake_params(), "resolution")});
        try {
            values.set("resolution", r.height_resolution);
        } catch (const Error&) {}
        if (draw_param_controls(values, bake_flag_hint("height")).changed)
            r.height_resolution = values.get_int("resolution");
        int dir = r.height_direction.y < -0.5f ? 0 : 1;
        ImGui::RadioButton("From above", &dir, 0);
        ImGui::SameLine();
        ImGui::RadioButton("From the front", &dir, 1);
        r.height_direction = dir == 0 ? glm::vec3(0, -1, 0) : glm::vec3(0, 0, -1);
    }
    ImGui::PopItemWidth();
    if (in_progress()) {
        ImGui::ProgressBar(job_.progress(), ImVec2(170.0f, 0.0f), job_.label().c_str());
        ImGui::SameLine();
        if (ImGui::Button("Cancel##bake")) cancel();
    } else if (ImGui::Button("Bake##start")) {  // "##": the section header is "Bake" too
        start(r);
    }
    const bool can_save = last_ != nullptr;
    if (!can_save) ImGui::BeginDisabled();
    ImGui::SetNextItemWidth(170.0f);
    ImGui::InputTextWithHint("##bake_save", "out.png", save_input_, sizeof save_input_);
    ImGui::SameLine();
    if (ImGui::Button("Save##bake")) save(save_input_);
    if (!can_save) ImGui::EndDisabled();
}

}  // namespace relief::viewer
