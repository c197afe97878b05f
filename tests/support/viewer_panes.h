// SPDX-License-Identifier: MIT
#pragma once
// What the headless viewer tests of variant and scene-value panes share: a deterministic plane viewer with
// given panes, the panes' labels, and how much two pane pictures differ.
#include "app/viewer/viewer.h"
#include "maps/image.h"

#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace relief::test {

/// A deterministic viewer on the plane with `panes` (`relief view --pane ...` texts).
inline viewer::ViewerOptions plane_viewer_options(std::vector<std::string> panes) {
    viewer::ViewerOptions o;
    o.deterministic = true;
    o.panes = std::move(panes);
    o.mesh = "plane";
    return o;
}

inline std::vector<std::string> pane_labels(const viewer::Viewer& v) {
    std::vector<std::string> out;
    for (const viewer::Pane& p : v.panes()) out.push_back(p.label);
    return out;
}

/// Share of pixels whose RGB differs by more than 8 codes (same-size images).
inline double differing_share(const maps::Image8& a, const maps::Image8& b) {
    long n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(a.at(x, y, c)) - int(b.at(x, y, c))) > 8) {
                    ++n;
                    break;
                }
    return double(n) / double(a.width * a.height);
}

}  // namespace relief::test
