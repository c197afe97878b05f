// SPDX-License-Identifier: MIT
// Height-map bump mapping, the seed's formulation (3.5.1).
#include "renderer/techniques/shader_technique.h"

namespace relief::renderer {

TechniqueInfo bump_info() {
    TechniqueInfo i;
    i.id = "bump";
    i.display_name = "Bump mapping (seed 3.5.1)";
    i.short_name = "Bump";
    i.explanation =
        "The height map is read at the four neighbours of the pixel's texel; their differences give two slope "
        "vectors whose cross product is a tilted normal, which the seed adds to the interpolated vertex normal. "
        "Only the lighting changes: the surface stays flat, so there is no parallax, no occlusion and a smooth "
        "silhouette. Adding the two normals halves the tilt (combine=seed); combine=tilt uses the tilted normal "
        "alone. It costs four height reads per pixel and needs per-vertex tangents.";
    i.params = {
        {.key = "strength", .label = "Strength", .type = ParamType::Float, .default_value = 1.0, .min = 0.0, .max = 4.0,
         .step = 0.05, .help = "multiplies the height differences H and V"},
        {.key = "combine", .label = "Combine", .type = ParamType::Choice, .default_value = 0, .choices = {"seed", "tilt"},
         .help = "seed: N = normalize(N_interp + Nh); tilt: N = Nh (the surface's own slope)"},
    };
    i.maps = kNeedsHeight;
    return i;
}

std::unique_ptr<Technique> make_bump() {
    ShaderTechnique::Config c;
    c.info = bump_info();
    c.programs = {{.label = "technique.bump", .vertex = kMeshVertexShader, .fragment = "techniques/bump/bump.frag"}};
    c.bindings = {{.key = "strength", .uniform = "u_bump_strength"}, {.key = "combine", .define = "BUMP_COMBINE"}};
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer
