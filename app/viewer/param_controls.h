// SPDX-License-Identifier: MIT
#pragma once
// The viewer's one widget generator: ImGui controls made from parameter declarations (core/params.h) for
// every panel (technique and scene parameters, map operations, bake settings): a slider per Float/Int
// (a logarithmic slider for positive ranges spanning more than 1000x, else a typed number for ranges wider
// than 4096), a checkbox per Bool, a combo per Choice, with the declaration's help as a tooltip. Nothing is
// written per parameter: a new declaration appears by itself.
#include "core/params.h"

#include <functional>
#include <map>
#include <string>

namespace relief::viewer {

struct ParamEdit {
    bool changed = false;    ///< a value changed this frame (while dragging too)
    bool committed = false;  ///< an edit finished (slider released, box ticked): for costly rebuilds
};

/// How a parameter is set outside the viewer, shown after its help ("--set pom.max_steps=..."); may be empty.
using ParamHint = std::function<std::string(const ParamSpec&)>;

/// One widget per parameter of `values` (ImGui IDs scoped by its owner id). `skip`: keys not shown.
ParamEdit draw_param_controls(ParamValues& values, const ParamHint& hint = {}, const std::vector<std::string>& skip = {});
/// "--set <owner>.<key>=...": the hint for technique and scene parameters.
ParamHint set_flag_hint(const std::string& owner_id);

/// The same widgets over text values (a map operation's `key=value`s as `relief gen` takes them): parses
/// `texts` against `specs` (unparsable entries show the default), draws, and writes every value back as
/// text when one changed. Returns true then.
bool draw_param_texts(const std::string& owner, const std::vector<ParamSpec>& specs, std::map<std::string, std::string>& texts,
                      const ParamHint& hint = {});

/// A "(?)" on the same line that shows `text` as a tooltip (defined in viewer_ui.cpp).
void help_marker(const char* text);

/// Every value as text, keyed "key" (Choice by name), as `--set id.key=value` takes them.
std::map<std::string, std::string> param_texts(const ParamValues& values);

}  // namespace relief::viewer
