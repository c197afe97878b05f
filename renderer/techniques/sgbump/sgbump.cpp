// SPDX-License-Identifier: MIT
// Bump mapping with the surface gradient (Mikkelsen 2020): no stored tangents.
#include "renderer/techniques/shader_technique.h"

namespace relief::renderer {

TechniqueInfo sgbump_info() {
    TechniqueInfo i;
    i.id = "sgbump";
    i.display_name = "Bump mapping, surface gradient (Mikkelsen 2020)";
    i.short_name = "SG bump";
    i.explanation =
        "The height's change across the screen and the position's change across the screen together give the "
        "surface gradient of the height, and the normal is tilted against it: n' = normalize(n - s*grad h). "
        "It needs no stored tangents, so mirrored or stretched UVs just work, and it models the same slope as the "
        "displaced surface. Like every bump method it changes only the lighting: no parallax, occlusion or "
        "silhouette. Two height reads per pixel plus screen-space derivatives.";
    i.params = {{.key = "strength", .label = "Strength", .type = ParamType::Float, .default_value = 1.0, .min = 0.0,
                 .max = 4.0, .step = 0.05, .help = "multiplies the surface gradient"}};
    i.maps = kNeedsHeight;
    return i;
}

std::unique_ptr<Technique> make_sgbump() {
    ShaderTechnique::Config c;
    c.info = sgbump_info();
    c.programs = {{.label = "technique.sgbump", .vertex = kMeshVertexShader, .fragment = "techniques/sgbump/sgbump.frag"}};
    c.bindings = {{.key = "strength", .uniform = "u_bump_strength"}};
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer
