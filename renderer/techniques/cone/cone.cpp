// SPDX-License-Identifier: MIT
// Cone step mapping (Dummer 2006) and relaxed cone step mapping with a final binary search (Policarpo and
// Oliveira, GPU Gems 3 ch. 18). The cone maps are made from the scene's heights on first use
// (TechniqueScene, maps::cone_ratio_map).
#include "renderer/techniques/parallax/family.h"

#include <algorithm>

namespace relief::renderer {

namespace {

std::unique_ptr<Technique> make_cone_technique(TechniqueInfo info, bool relaxed) {
    ShaderTechnique::Config c;
    c.info = std::move(info);
    c.programs = {{.label = "technique." + c.info.id, .vertex = kMeshVertexShader, .fragment = "techniques/cone/cone.frag",
                   .defines = {std::string("CONE_RELAXED ") + (relaxed ? "1" : "0")}}};
    c.bindings = {{.key = "steps", .uniform = "u_cone_steps"},
                  {.key = "stop_gap", .uniform = "u_stop_gap"},
                  {.key = "shadows", .define = "PARALLAX_SHADOWS"},
                  {.key = "shadow_steps", .uniform = "u_shadow_steps"},
                  {.key = "silhouette", .define = "PARALLAX_SILHOUETTE"}};
    if (relaxed) {
        c.bindings.push_back({.key = "refine_steps", .uniform = "u_refine_steps"});
        c.bindings.push_back({.key = "refine", .define = "RCONE_SECANT"});
        c.bindings.push_back({.key = "step_downs", .uniform = "u_step_downs"});
    }
    // The family's count, with the refinement the values choose (the secant's bracket end, or the halvings)
    // and the step downs' reads.
    c.fetches_per_pixel = [](const ParamValues& v) {
        double reads = parallax::march_fetches_per_pixel(v);
        if (!v.find("refine")) return reads;
        if (v.get_int("refine") == 1) reads += 1.0 - v.get("refine_steps");  // one bracket end, no halvings
        return reads + std::max(v.get("step_downs"), 0.0);
    };
    return std::make_unique<ShaderTechnique>(std::move(c));
}

/// Both cone techniques' step limit.
ParamSpec cone_steps_param(const char* help) {
    return {.key = "steps",
            .label = "Cone steps",
            .type = ParamType::Int,
            .default_value = 24,
            .min = 1,
            .max = 256,
            .step = 1,
            .help = help};
}

/// Both cone techniques' early stop (cone.frag).
ParamSpec stop_gap_param() {
    return {.key = "stop_gap",
            .label = "Stop gap",
            .type = ParamType::Float,
            .default_value = 0.002,
            .min = 0.0,
            .max = 0.05,
            .step = 0.001,
            .help =
                "stop stepping when the ray is this close above a texel's top (units of the height scale); 0: "
                "only when it reaches or passes it"};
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
        "on the hit from above and never quite reaches it, so it stops once the ray is within the stop gap above "
        "the surface instead of creeping on until its steps run out. The map costs "
        "a pre-pass (the cone search); it holds each texel's height beside its cone, so a step is one texture read, "
        "measured to the cone's tip, the top of the nearest texel.";
    i.params = {cone_steps_param("cone steps along the view ray"), stop_gap_param()};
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
        "surface, but then the crossing lies within the last jump and a short binary search finds it. Like cone "
        "stepping it only creeps towards a floor or along a slope the ray grazes (each jump ends above its cone's "
        "tip), so a ray still above the surface after its steps takes one more, straight down to the depth under "
        "it, which lands on a flat floor exactly (over a floor that falls ahead it is still above, so it steps down "
        "again, up to the step downs' count); those steps and the search read the filtered height. The search "
        "may be Policarpo's halvings or one secant step, as POM's (cheaper, nearly as exact). The price is "
        "the cone map's longer pre-pass; a step is one read (the texel's height and its cone, in one map).";
    i.params = {
        cone_steps_param("relaxed cone steps along the view ray"),
        {.key = "refine_steps",
         .label = "Binary steps",
         .type = ParamType::Int,
         .default_value = 6,
         .min = 0,
         .max = 16,
         .step = 1,
         .help = "binary refinement: halvings of the last step"},
        {.key = "refine",
         .label = "Refinement",
         .type = ParamType::Choice,
         .default_value = 0,
         .choices = {"binary", "secant"},
         .help = "binary: halve the last step towards the crossing (Policarpo and Oliveira); secant: one straight line "
                 "between the last step's ends, two reads, as POM's refinement"},
        {.key = "step_downs",
         .label = "Step downs",
         .type = ParamType::Int,
         .default_value = 4,
         .min = 0,
         .max = 8,
         .step = 1,
         .help = "steps straight down to the filtered surface after the cone steps while the ray is above it, each "
                 "after the first one more read: over a floor that falls ahead one leaves the ray short of the hit"},
        stop_gap_param(),
    };
    for (const ParamSpec& p : parallax::option_params()) i.params.push_back(p);
    i.maps = kNeedsHeight | kNeedsRelaxedConeMap;
    return i;
}

std::unique_ptr<Technique> make_cone() { return make_cone_technique(cone_info(), false); }
std::unique_ptr<Technique> make_rcone() { return make_cone_technique(rcone_info(), true); }

}  // namespace relief::renderer
