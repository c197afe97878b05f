// SPDX-License-Identifier: MIT
#pragma once
// Bounded work per pane (issue 14): a pane's triangles are estimated before it draws (the submitted mesh
// times the technique's GS/tessellation amplification), and a draw past the budget is refused with a
// message that says how to raise it, instead of a frame that runs for minutes (`--set tess.level=64` on a
// dense mesh is billions of triangles on llvmpipe).
#include "core/error.h"

#include <cstdint>
#include <string>

namespace relief::renderer {

/// Triangles one pane may draw per frame unless RELIEF_PANE_TRIANGLES says otherwise. On this project's
/// llvmpipe machines (2 cores, shared) tessellation at level 8 on the sphere (2.5e5 triangles) took 1.0 s a
/// frame and level 64 (1.6e7) did not finish one `relief render` in 5 minutes; 8e6 keeps a refused frame
/// under about half a minute there, and is far above every built-in default.
constexpr std::uint64_t kDefaultPaneTriangleBudget = 8'000'000;
constexpr const char* kPaneBudgetVariable = "RELIEF_PANE_TRIANGLES";

/// Thrown by a technique's draw() when its estimate is past the budget (or the budget is malformed); what()
/// is one line.
struct PaneOverBudget : Error {
    using Error::Error;
};

/// The budget: RELIEF_PANE_TRIANGLES (a whole number; 0 = no limit) or kDefaultPaneTriangleBudget.
/// A malformed value throws PaneOverBudget naming the variable (so a viewer shows it like a refusal).
std::uint64_t pane_triangle_budget();

/// Throws PaneOverBudget if `submitted` triangles amplified `amplification` times exceed `budget` (0: none).
/// `technique` is the technique id, for the message ("tess: about 3.4e+09 triangles ...").
void check_pane_budget(const std::string& technique, std::uint64_t submitted, double amplification, std::uint64_t budget);

}  // namespace relief::renderer
