// SPDX-License-Identifier: MIT
// Tangent-space normal mapping with a selectable tangent basis.
#include "renderer/techniques/shader_technique.h"

namespace relief::renderer {

TechniqueInfo normal_info() {
    TechniqueInfo i;
    i.id = "normal";
    i.display_name = "Normal mapping (tangent space)";
    i.short_name = "Normal map";
    i.explanation =
        "A normal map made from the height map stores each texel's tilted normal in the surface's own tangent "
        "frame; the shader decodes it and turns it into world space with the tangent, bitangent and normal. "
        "basis=vertex uses per-vertex tangents with a handedness sign (MikkTSpace convention), smooth across "
        "triangles and right on mirrored UVs; basis=triangle uses the seed's per-triangle T, B, N with "
        "Gram-Schmidt, which shows facets on curved meshes and flips on mirrored UVs. One texture read per pixel, "
        "but still flat geometry: no parallax or silhouette.";
    i.params = {
        {"basis", "Tangent basis", ParamType::Choice, 0, 0, 1, 1,
         "vertex: per-vertex tangents + sign; triangle: the seed's per-triangle Gram-Schmidt TBN", "",
         {"vertex", "triangle"}, "NORMAL_BASIS"},
        {"strength", "Strength", ParamType::Float, 1.0, 0.0, 4.0, 0.05, "scales the map's tangential components",
         "u_normal_strength", {}},
    };
    i.maps = kNeedsTangentNormal;
    return i;
}

std::unique_ptr<Technique> make_normal() {
    ShaderTechnique::Config c;
    c.info = normal_info();
    c.programs = {{"technique.normal", kMeshVertexShader, "", "", "", "techniques/normal/normal.frag", {}}};
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer
