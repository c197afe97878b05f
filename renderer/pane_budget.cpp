// SPDX-License-Identifier: MIT
#include "renderer/pane_budget.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace relief::renderer {

std::uint64_t pane_triangle_budget() {
    const char* text = std::getenv(kPaneBudgetVariable);
    if (!text || !*text) return kDefaultPaneTriangleBudget;
    std::uint64_t v = 0;
    const char* end = text + std::strlen(text);
    const auto [p, ec] = std::from_chars(text, end, v);
    if (ec != std::errc() || p != end)
        throw PaneOverBudget(std::string(kPaneBudgetVariable) + "='" + text + "': must be a whole number of triangles (0 = no limit)");
    return v;
}

void check_pane_budget(const std::string& technique, std::uint64_t submitted, double amplification, std::uint64_t budget) {
    if (budget == 0) return;
    const double estimate = double(submitted) * amplification;
    if (!(estimate > double(budget))) return;
    char line[400];
    std::snprintf(line, sizeof line,
                  "%s: about %.2g triangles per frame (%llu submitted x %.0f), over the pane budget of %.2g; "
                  "lower its level or density, or raise the budget with %s=N (0 = no limit)",
                  technique.c_str(), estimate, static_cast<unsigned long long>(submitted), amplification, double(budget),
                  kPaneBudgetVariable);
    throw PaneOverBudget(line);
}

}  // namespace relief::renderer
