// SPDX-License-Identifier: MIT
// Relief mapping (linear search + binary search).
#include "renderer/techniques/parallax/family.h"

namespace relief::renderer {

TechniqueInfo relief_info() {
    TechniqueInfo i;
    i.id = "relief";
    i.display_name = "Relief mapping (binary search)";
    i.short_name = "Relief";
    i.explanation =
        "The view ray is first marched in coarse layers to find a segment that crosses the height field, then "
        "that segment is halved again and again (binary search) to close in on the intersection. Few linear "
        "steps plus a handful of binary steps give an accurate hit; too few linear steps can jump over thin "
        "features entirely. Cost: linear plus binary steps, one height read each.";
    i.params = {
        {"steps", "Linear steps", ParamType::Int, 16, 2, 256, 1, "layers of the coarse linear search", "u_max_steps", {}},
        {"refine_steps", "Binary steps", ParamType::Int, 6, 0, 16, 1, "halvings of the crossing segment", "u_refine_steps", {}},
    };
    for (const ParamSpec& p : parallax::option_params()) i.params.push_back(p);
    i.maps = kNeedsHeight;
    return i;
}

std::unique_ptr<Technique> make_relief() { return parallax::make(relief_info(), parallax::Method::Relief); }

}  // namespace relief::renderer
