// SPDX-License-Identifier: MIT
#pragma once
// ImGui controls generated from parameter declarations (ParamSpec): a slider per Float/Int, a
// checkbox per Bool, a combo per Choice, with the spec's help as a tooltip. Nothing is written per
// technique: a new parameter in a TechniqueInfo appears here by itself.
#include "renderer/technique.h"

#include <map>
#include <string>

namespace relief::viewer {

struct ParamEdit {
    bool changed = false;    ///< a value changed this frame (while dragging too)
    bool committed = false;  ///< an edit finished (slider released, box ticked): for costly rebuilds
};

ParamEdit draw_param_controls(ParamValues& values);

/// A "(?)" on the same line that shows `text` as a tooltip (defined in viewer_ui.cpp).
void help_marker(const char* text);

/// Every value as text, keyed "key" (Choice by name), as `--set id.key=value` takes them.
std::map<std::string, std::string> param_texts(const ParamValues& values);

}  // namespace relief::viewer
