// SPDX-License-Identifier: MIT
// Phong shading: interpolated vertex normals, the "no detail" baseline. Uses the foundation's scene shaders.
#include "renderer/techniques/shader_technique.h"

namespace relief::renderer {

TechniqueInfo phong_info() {
    TechniqueInfo i;
    i.id = "phong";
    i.display_name = "Phong shading (vertex normals)";
    i.short_name = "Phong";
    i.explanation =
        "The vertex normals are interpolated across each triangle and the light is computed per pixel "
        "(Blinn-Phong specular by default, classic Phong with scene.specular=phong). Curved meshes look smooth, "
        "but no surface detail is shown: this is the baseline every detail technique adds to, and the cost "
        "all benchmark numbers are divided by.";
    i.maps = kNeedsNoMaps;
    i.mesh_form = MeshForm::Triangles;
    return i;
}

std::unique_ptr<Technique> make_phong() {
    ShaderTechnique::Config c;
    c.info = phong_info();
    c.programs = {{.label = "technique.phong", .vertex = kMeshVertexShader, .fragment = "scene/shaded.frag"}};
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer
