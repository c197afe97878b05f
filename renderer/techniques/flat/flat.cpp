// SPDX-License-Identifier: MIT
// Flat shading: one normal per triangle, no detail. Uses the foundation's scene shaders.
#include "renderer/techniques/shader_technique.h"

namespace relief::renderer {

TechniqueInfo flat_info() {
    TechniqueInfo i;
    i.id = "flat";
    i.display_name = "Flat shading";
    i.short_name = "Flat";
    i.explanation =
        "Every triangle is lit with its own face normal, so the mesh shows its facets. No map is read: the bricks "
        "are not there at all. It is the cheapest way to light a mesh and shows what the geometry alone looks "
        "like. The face normal comes from screen-space derivatives of the position in the fragment shader.";
    i.maps = kNeedsNoMaps;
    i.mesh_form = MeshForm::Triangles;
    return i;
}

std::unique_ptr<Technique> make_flat() {
    ShaderTechnique::Config c;
    c.info = flat_info();
    c.programs = {{.label = "technique.flat", .vertex = kMeshVertexShader, .fragment = "scene/shaded.frag", .defines = {"SHADING_FLAT"}}};
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer
