// SPDX-License-Identifier: MIT
// Vertex-shader displacement of a dense mesh.
#include "renderer/techniques/shader_technique.h"

namespace relief::renderer {

TechniqueInfo vs_info() {
    TechniqueInfo i;
    i.id = "vs";
    i.display_name = "Vertex-shader displacement (dense mesh)";
    i.short_name = "VS displace";
    i.explanation =
        "A densely subdivided copy of the mesh is drawn and the vertex shader moves every vertex along its normal "
        "by the height map. This is real geometry, so silhouettes and occlusion are right, but only at the "
        "vertices: detail finer than the mesh spacing is lost and the dense mesh costs memory and vertex work "
        "everywhere, even far away. Shading normals come from the height map.";
    i.params = {{.key = "density", .label = "Subdivision", .type = ParamType::Int, .default_value = 6, .min = 1, .max = 32,
                 .step = 1, .help = "subdivision factor of the scene mesh (plane: 16*density quads per side)"}};
    i.maps = kNeedsHeight;
    i.mesh_form = MeshForm::Dense;
    return i;
}

std::unique_ptr<Technique> make_vs() {
    ShaderTechnique::Config c;
    c.info = vs_info();
    c.programs = {{.label = "technique.vs", .vertex = "techniques/vs/displace.vert", .fragment = "techniques/common/height_normal.frag"}};
    c.make_mesh = [](const TechniqueSceneData& scene, const ParamValues& v) { return scene.make_mesh(v.get_int("density")); };
    c.mesh_key = [](const ParamValues& v) { return v.to_string(); };
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer
