// SPDX-License-Identifier: MIT
#include "app/viewer/param_controls.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace relief::viewer {

ParamEdit draw_param_controls(ParamValues& values) {
    ParamEdit edit;
    ImGui::PushID(values.owner_id().c_str());
    for (const ParamSpec& spec : values.specs()) {
        const char* label = spec.label.empty() ? spec.key.c_str() : spec.label.c_str();
        bool changed = false;
        double v = values.get(spec.key);
        switch (spec.type) {
            case ParamType::Float: {
                float f = float(v);
                const bool wide = spec.max / std::max(spec.min, 1e-9) > 1000.0 && spec.min > 0.0;
                changed = ImGui::SliderFloat(label, &f, float(spec.min), float(spec.max), "%.3f",
                                             wide ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
                if (changed && spec.step > 0.0) f = float(std::round(f / spec.step) * spec.step);
                v = std::clamp(double(f), spec.min, spec.max);
                break;
            }
            case ParamType::Int: {
                int i = int(v);
                changed = ImGui::SliderInt(label, &i, int(spec.min), int(spec.max));
                if (changed && spec.step > 1.0) i = int(std::round(double(i) / spec.step) * spec.step);
                v = std::clamp(double(i), spec.min, spec.max);
                break;
            }
            case ParamType::Bool: {
                bool b = v != 0.0;
                changed = ImGui::Checkbox(label, &b);
                v = b ? 1.0 : 0.0;
                break;
            }
            case ParamType::Choice: {
                const int current = int(v);
                const char* preview = current >= 0 && current < int(spec.choices.size()) ? spec.choices[size_t(current)].c_str() : "?";
                if (ImGui::BeginCombo(label, preview)) {
                    for (int c = 0; c < int(spec.choices.size()); ++c) {
                        if (ImGui::Selectable(spec.choices[size_t(c)].c_str(), c == current)) {
                            v = c;
                            changed = c != current;
                        }
                    }
                    ImGui::EndCombo();
                }
                break;
            }
        }
        if (!spec.help.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s  (--set %s.%s=...)", spec.help.c_str(),
                                                                            values.owner_id().c_str(), spec.key.c_str());
        if (changed) {
            values.set(spec.key, v);
            edit.changed = true;
        }
        // Sliders commit on release; checkboxes and combos at once.
        if (ImGui::IsItemDeactivatedAfterEdit() || (changed && (spec.type == ParamType::Bool ||
                                                                 spec.type == ParamType::Choice))) {
            edit.committed = true;
        }
    }
    ImGui::PopID();
    return edit;
}

std::map<std::string, std::string> param_texts(const ParamValues& values) {
    std::map<std::string, std::string> out;
    for (const ParamSpec& spec : values.specs()) {
        if (spec.type == ParamType::Choice) {
            out[spec.key] = values.get_choice(spec.key);
        } else if (spec.type == ParamType::Bool) {
            out[spec.key] = values.get_bool(spec.key) ? "true" : "false";
        } else {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.9g", values.get(spec.key));
            out[spec.key] = buf;
        }
    }
    return out;
}

}  // namespace relief::viewer
