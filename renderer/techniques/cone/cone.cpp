// SPDX-License-Identifier: MIT
// Cone step mapping (Dummer 2006) and relaxed cone step mapping with a final binary search (Policarpo and
// Oliveira, GPU Gems 3 ch. 18). The cone maps are made from the scene's heights on first use
// (TechniqueScene, maps::cone_ratio_map).
#include "renderer/techniques/parallax/family.h"

namespace relief::renderer {

namespace {

std::unique_ptr<Technique> make_cone_technique(TechniqueInfo info, bool relaxed) {
    ShaderTechnique::Config c;
    c.info = std::move(info);
    c.programs = {{"technique." + c.info.id, kMeshVertexShader, "", "", "", "techniques/cone/cone.frag",
                   {std::string("CONE_RELAXED ") + (relaxed ? "1" : "0")}}};
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace

TechniqueInfo cone_info() {
    TechniqueInfo i;
    i.id = "cone";
    i.display_name = "Cone step mapping (Dummer)";
    i.short_name = "Cone";
    i.explanation =
        "A cone map stores, for every texel, the widest upward cone from its top that no relief rises into. The "
        "view ray reads it and jumps straight to that cone's boundary: long jumps over open space, short ones near "
        "walls, and it never passes under the surface, so there is no overshoot and no stair-stepping. It closes in "
        "on the hit from above and never quite reaches it, so the few last steps are spent creeping; the map costs "
        "a pre-pass (the cone search) and one more texture read per step.";
    i.params = {{"steps", "Cone steps", ParamType::Int, 24, 1, 256, 1, "cone steps along the view ray", "u_cone_steps", {}}};
    for (const ParamSpec& p : parallax::option_params()) i.params.push_back(p);
    i.maps = kNeedsHeight | kNeedsConeMap;
    return i;
}

TechniqueInfo rcone_info() {
    TechniqueInfo i;
    i.id = "rcone";
    i.display_name = "Relaxed cone step mapping (Policarpo)";
    i.short_name = "Relaxed cone";
    i.explanation =
        "Relaxed cones are wider: they may contain relief, as long as a ray entering one crosses the surface at "
        "most once inside it. The ray jumps to the cone boundary as in cone stepping, so it may land under the "
        "surface, but then the crossing lies within the last jump and a short binary search finds it. Fewer steps "
        "than cone stepping or POM reach the same hit; the price is the cone map's longer pre-pass.";
    i.params = {
        {"steps", "Cone steps", ParamType::Int, 10, 1, 256, 1, "relaxed cone steps along the view ray", "u_cone_steps", {}},
        {"refine_steps", "Binary steps", ParamType::Int, 6, 0, 16, 1, "halvings of the last step", "u_refine_steps", {}},
    };
    for (const ParamSpec& p : parallax::option_params()) i.params.push_back(p);
    i.maps = kNeedsHeight | kNeedsRelaxedConeMap;
    return i;
}

std::unique_ptr<Technique> make_cone() { return make_cone_technique(cone_info(), false); }
std::unique_ptr<Technique> make_rcone() { return make_cone_technique(rcone_info(), true); }

}  // namespace relief::renderer
