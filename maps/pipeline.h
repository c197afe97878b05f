// SPDX-License-Identifier: MIT
#pragma once
// A map stack as data: the steps of a `relief gen` pipeline (operations of maps/operations.h with their
// parameters, and "save" steps that write the current map), checked against the operation table, and the
// JSON stack file that `relief gen --stack F.json` runs and the viewer's map generator saves and loads.
//
// Stack file (version 1):
//   {"relief_stack": 1,
//    "steps": [{"operation": "height-from-photo", "params": {"bands": 5, "fine": 1, "coarse": 1, "edge": "clamp"}},
//              {"operation": "save", "path": "h.png", "bits": 16},
//              {"operation": "normal", "params": {...}, "enabled": false}]}
// Parameters are written with their declared types (core/params.h): Int and Float as numbers, Bool as
// true/false, Choice as the choice's name; every declared parameter is written, so a stack runs the same
// when a default changes. On reading, values are checked as on the command line.
#include "maps/operations.h"

#include <string>
#include <vector>

namespace relief::maps {

inline constexpr const char* kSaveStep = "save";

inline bool is_save_step(const PipelineStep& step) { return step.operation == kSaveStep; }

/// A save step's depth ("bits": 8, 16 or 32), or 0 = the command's --bits or the format's default.
int save_step_bits(const PipelineStep& step);

/// Checks one step (as check_stack, without the step number in front of the message).
void check_step(const PipelineStep& step, const std::vector<OperationSpec>& ops);
/// Checks every step: known operation, parameters valid for its declaration (resolve_params), a save step
/// with a non-empty "path" and at most "bits" (8|16|32) beside it. Throws relief::Error "step N (name): ...".
void check_stack(const std::vector<PipelineStep>& steps, const std::vector<OperationSpec>& ops);

/// The stack file text (see above). Operations' parameters are resolved first (check_stack's errors).
std::string stack_to_json(const std::vector<PipelineStep>& steps, const std::vector<OperationSpec>& ops);
/// Parses and checks a stack file's text; `source` names it in errors ("F.json: step 2 (blur): r: ...").
std::vector<PipelineStep> stack_from_json(const std::string& text, const std::vector<OperationSpec>& ops,
                                          const std::string& source = "stack");

/// Reads a stack file (relief::Error naming the file when it cannot be read, is not a stack or a step is bad).
std::vector<PipelineStep> load_stack(const std::string& path, const std::vector<OperationSpec>& ops);
/// Writes a stack file atomically (core/atomic_file.h).
void save_stack(const std::string& path, const std::vector<PipelineStep>& steps, const std::vector<OperationSpec>& ops);

}  // namespace relief::maps
