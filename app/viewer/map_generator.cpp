// SPDX-License-Identifier: MIT
#include "app/viewer/map_generator.h"

#include "app/viewer/param_controls.h"

#include "core/error.h"
#include "maps/normal_encoding.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

namespace relief::viewer {

MapStackOutput evaluate_recipe(const MapRecipe& recipe, const maps::ProgressFn& progress) {
    MapStackOutput out;
    const size_t enabled = size_t(std::count_if(recipe.steps.begin(), recipe.steps.end(), [](const MapStep& s) { return s.enabled; }));
    const float parts = float(enabled + (recipe.loaded ? 0 : 1));
    float done = 0.0f;
    if (recipe.loaded) {
        out.original = *recipe.loaded;
    } else {
        out.original = maps::run_operation(recipe.generator, {}, recipe.generator_params, maps::sub_progress(progress, 0.0f, 1.0f / parts));
        done = 1.0f;
    }
    const maps::Map* current = &out.original;
    for (const MapStep& step : recipe.steps) {
        if (!step.enabled || step.operation == maps::kSaveStep) {
            out.after_step.push_back(*current);
        } else {
            maps::Map result =
                maps::run_operation(step.operation, {*current}, step.params,
                                    maps::sub_progress(progress, done / parts, (done + 1.0f) / parts), &out.report);
            if (result.kind == maps::MapKind::Normal && !result.source_height)
                maps::keep_source_height(result, {*current});
            out.after_step.push_back(std::move(result));
            done += 1.0f;
        }
        current = &out.after_step.back();
    }
    if (progress && !progress(1.0f)) throw Cancelled();
    return out;
}

std::vector<maps::PipelineStep> recipe_steps(const MapRecipe& recipe) {
    std::vector<maps::PipelineStep> steps;
    if (!recipe.loaded) steps.push_back({recipe.generator, recipe.generator_params, true});
    for (const MapStep& s : recipe.steps) steps.push_back({s.operation, s.params, s.enabled});
    return steps;
}

void apply_stack(MapRecipe& recipe, const std::vector<maps::PipelineStep>& steps,
                 const std::vector<maps::OperationSpec>& ops) {
    size_t first = 0;
    if (!steps.empty() && !maps::is_save_step(steps[0])) {
        const maps::OperationSpec* spec = maps::find_operation(ops, steps[0].operation);
        if (spec && spec->inputs == 0) {
            recipe.generator = steps[0].operation;
            recipe.generator_params = steps[0].params;
            recipe.loaded.reset();
            recipe.loaded_path.clear();
            first = 1;
        }
    }
    recipe.steps.clear();
    for (size_t i = first; i < steps.size(); ++i)
        recipe.steps.push_back({steps[i].operation, steps[i].params, steps[i].enabled});
}

maps::Image8 display_image(const maps::Map& map) {
    const maps::ImageF& img = map.image;
    maps::Image8 out(img.width, img.height, 3, 0, maps::ColorSpace::Srgb);
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                const int src = img.channels >= 3 ? c : 0;
                const float v = img.at(x, y, src);
                out.at(x, y, c) = map.kind == maps::MapKind::Normal && img.channels >= 3
                                      ? maps::encode_normal_component(v)
                                      : std::uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
            }
        }
    }
    return out;
}

MapGeneratorPanel::MapGeneratorPanel() : ops_(maps::all_operations()) {
    // Start the way the seed's Normal Maker is used: a height map, then a normal map made from it.
    recipe_.generator = "bricks";
    recipe_.steps.push_back({"normal", {}, true});
}

const maps::Map* MapGeneratorPanel::result() const {
    if (!output_) return nullptr;
    return output_->after_step.empty() ? &output_->original : &output_->after_step.back();
}

void MapGeneratorPanel::wait() {
    while (job_.running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    update();
}

bool MapGeneratorPanel::update() {
    bool arrived = false;
    if (job_.done()) {
        std::string error;
        std::unique_ptr<MapStackOutput> r = job_.take_result(&error);
        if (r) {
            output_ = std::move(*r);
            error_.clear();
            upload_views();
            arrived = true;
            ++result_serial_;
        } else if (!error.empty()) {
            error_ = error;
        }
    }
    if (dirty_) {
        dirty_ = false;
        MapRecipe copy = recipe_;
        job_.start("map stack", [copy = std::move(copy)](JobControl& control) {
            return evaluate_recipe(copy, [&control](float f) {  // throws Cancelled once asked to stop
                control.set_progress(f);
                return !control.cancelled();
            });
        });
    }
    return arrived;
}

void MapGeneratorPanel::upload_views() {
    const auto upload = [](renderer::gl::Texture& tex, int (&size)[2], const maps::Map& map) {
        const maps::Image8 img = display_image(map);
        if (!tex || size[0] != img.width || size[1] != img.height) {
            tex = renderer::gl::create_texture(GL_TEXTURE_2D, "viewer.generator");
            glTextureStorage2D(tex.id(), 1, GL_RGB8, img.width, img.height);
            glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            size[0] = img.width;
            size[1] = img.height;
        }
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        // Row 0 first: ImGui draws it at the top with uv (0,0) at the top-left.
        glTextureSubImage2D(tex.id(), 0, 0, 0, img.width, img.height, GL_RGB, GL_UNSIGNED_BYTE, img.pixels.data());
    };
    upload(original_texture_, texture_size_[0], output_->original);
    const int working = selected_step_ >= 0 && selected_step_ < int(output_->after_step.size()) ? selected_step_
                                                                                                : int(output_->after_step.size()) - 1;
    upload(working_texture_, texture_size_[1], working >= 0 ? output_->after_step[size_t(working)] : output_->original);
    upload(result_texture_, texture_size_[2], *result());
}

bool MapGeneratorPanel::draw_params(const maps::OperationSpec& spec, std::map<std::string, std::string>& values) {
    return draw_param_texts(spec.name, spec.params, values);  // the viewer's one widget generator
}

void MapGeneratorPanel::draw(bool* open) {
    if (!*open) return;
    ImGui::SetNextWindowSize(ImVec2(560.0f, 640.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowPos(ImVec2(390.0f, 20.0f), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Map generator", open)) {
        ImGui::End();
        return;
    }
    bool changed = false;
    ImGui::BeginChild("controls", ImVec2(260.0f, 0.0f));
    ImGui::PushItemWidth(140.0f);
    ImGui::TextUnformatted("Original");
    int source = recipe_.loaded ? 1 : 0;
    changed |= ImGui::RadioButton("Generator", &source, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("Image", &source, 1);
    if (source == 0 && recipe_.loaded) recipe_.loaded.reset();
    if (source == 0) {
        if (ImGui::BeginCombo("##generator", recipe_.generator.c_str())) {
            for (const maps::OperationSpec& op : ops_) {
                if (op.inputs != 0) continue;
                if (ImGui::Selectable(op.name.c_str(), op.name == recipe_.generator)) {
                    recipe_.generator = op.name;
                    recipe_.generator_params.clear();
                    changed = true;
                }
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", op.summary.c_str());
            }
            ImGui::EndCombo();
        }
        if (const maps::OperationSpec* g = maps::find_operation(ops_, recipe_.generator)) changed |= draw_params(*g, recipe_.generator_params);
    } else {
        ImGui::InputTextWithHint("##load", "image path", load_path_, sizeof load_path_);
        ImGui::SameLine();
        if (ImGui::Button("Load")) {
            try {
                recipe_.loaded = maps::load_map(load_path_);
                recipe_.loaded_path = load_path_;
                changed = true;
            } catch (const Error& e) {
                error_ = e.what();
            }
        }
        if (recipe_.loaded) ImGui::TextDisabled("%s", recipe_.loaded_path.c_str());
    }
    ImGui::Separator();
    ImGui::TextUnformatted("Operations (top to bottom)");
    for (int i = 0; i < int(recipe_.steps.size()); ++i) {
        MapStep& step = recipe_.steps[size_t(i)];
        ImGui::PushID(i);
        changed |= ImGui::Checkbox("##on", &step.enabled);
        ImGui::SameLine();
        const bool open_step = ImGui::TreeNodeEx(step.operation.c_str(), selected_step_ == i ? ImGuiTreeNodeFlags_Selected : 0);
        if (ImGui::IsItemClicked()) {
            selected_step_ = i;
            if (output_) upload_views();
        }
        if (open_step) {
            if (const maps::OperationSpec* op = maps::find_operation(ops_, step.operation)) changed |= draw_params(*op, step.params);
            else if (step.operation == maps::kSaveStep)
                ImGui::TextDisabled("writes %s (relief gen --stack)", step.params["path"].c_str());
            if (ImGui::SmallButton("up") && i > 0) {
                std::swap(recipe_.steps[size_t(i)], recipe_.steps[size_t(i - 1)]);
                changed = true;
            }
            ImGui::SameLine();
            if (ImGui::SmallButton("down") && i + 1 < int(recipe_.steps.size())) {
                std::swap(recipe_.steps[size_t(i)], recipe_.steps[size_t(i + 1)]);
                changed = true;
            }
            ImGui::SameLine();
            if (ImGui::SmallButton("remove")) {
                recipe_.steps.erase(recipe_.steps.begin() + i);
                changed = true;
                ImGui::TreePop();
                ImGui::PopID();
                break;
            }
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    std::vector<const maps::OperationSpec*> filters;
    for (const maps::OperationSpec& op : ops_)
        if (op.inputs == 1) filters.push_back(&op);
    add_choice_ = std::clamp(add_choice_, 0, int(filters.size()) - 1);
    if (!filters.empty()) {
        if (ImGui::BeginCombo("##add", filters[size_t(add_choice_)]->name.c_str())) {
            for (int i = 0; i < int(filters.size()); ++i) {
                if (ImGui::Selectable(filters[size_t(i)]->name.c_str(), i == add_choice_)) add_choice_ = i;
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", filters[size_t(i)]->summary.c_str());
            }
            ImGui::EndCombo();
        }
        ImGui::SameLine();
        if (ImGui::Button("Add")) {
            recipe_.steps.push_back({filters[size_t(add_choice_)]->name, {}, true});
            selected_step_ = int(recipe_.steps.size()) - 1;
            changed = true;
        }
    }
    if (ImGui::Button("Restore original")) {
        recipe_.steps.clear();
        selected_step_ = -1;
        changed = true;
    }
    ImGui::Separator();
    ImGui::Checkbox("Send result to the scene's maps", &send_to_scene);
    ImGui::InputText("##save", save_path_, sizeof save_path_);
    ImGui::SameLine();
    if (ImGui::Button("Save PNG") && result()) {
        try {
            maps::save_map(save_path_, *result(), 8);
            status_ = std::string("saved ") + save_path_;
        } catch (const Error& e) {
            error_ = e.what();
        }
    }
    // The stack as a file `relief gen --stack` runs (maps/pipeline.h), and back.
    ImGui::InputText("##stack", stack_path_, sizeof stack_path_);
    ImGui::SameLine();
    if (ImGui::Button("Save stack")) {
        try {
            maps::save_stack(stack_path_, recipe_steps(recipe_), ops_);
            status_ = std::string("saved ") + stack_path_ +
                      (recipe_.loaded ? " (run it with relief gen --in IMAGE --stack)" : "");
        } catch (const Error& e) {
            error_ = e.what();
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("Load stack")) {
        try {
            apply_stack(recipe_, maps::load_stack(stack_path_, ops_), ops_);
            selected_step_ = -1;
            changed = true;
            status_ = std::string("loaded ") + stack_path_;
        } catch (const Error& e) {
            error_ = e.what();
        }
    }
    ImGui::PopItemWidth();
    ImGui::EndChild();
    ImGui::SameLine();

    ImGui::BeginGroup();
    ImGui::RadioButton("Original", &view_, 0);
    ImGui::SameLine();
    ImGui::RadioButton("Working", &view_, 1);
    ImGui::SameLine();
    ImGui::RadioButton("Result", &view_, 2);
    const renderer::gl::Texture* shown[] = {&original_texture_, &working_texture_, &result_texture_};
    const float side = std::max(64.0f, std::min(ImGui::GetContentRegionAvail().x, ImGui::GetContentRegionAvail().y - 60.0f));
    if (*shown[view_]) {
        ImGui::Image(reinterpret_cast<ImTextureID>(std::uintptr_t(shown[view_]->id())), ImVec2(side, side));
        ImGui::TextDisabled("%dx%d", texture_size_[view_][0], texture_size_[view_][1]);
    } else {
        ImGui::Dummy(ImVec2(side, side));
    }
    if (job_.running()) {
        ImGui::ProgressBar(job_.progress(), ImVec2(side - 70.0f, 0.0f));
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) job_.cancel();
    }
    if (!error_.empty()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", error_.c_str());
        ImGui::PopTextWrapPos();
    }
    if (!status_.empty()) ImGui::TextDisabled("%s", status_.c_str());
    if (output_)
        for (const std::string& line : output_->report) ImGui::TextDisabled("%s", line.c_str());
    ImGui::EndGroup();
    ImGui::End();
    if (changed) dirty_ = true;
}

}  // namespace relief::viewer
