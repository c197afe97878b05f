// SPDX-License-Identifier: MIT
// Ground truth: the mesh really displaced on the CPU, shaded with its own (displaced) normals.
#include "renderer/techniques/truth/truth.h"

#include "mesh/tangents.h"
#include "renderer/techniques/shader_technique.h"
#include "shaders/common/height_convention.h"

namespace relief::renderer {

mesh::Mesh make_displaced_truth_mesh(const TechniqueSceneData& scene, int density) {
    mesh::Mesh m = scene.make_mesh(density);
    const float s = scene.height_scale();
    // Along the shared displacement normal by the seam-consistent height (mesh/displacement.h), as the
    // displacement techniques do: the copies of a split vertex stay together.
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        mesh::Vertex& v = m.vertices[i];
        const mesh::DisplacementVertex& d = m.displacement[i];
        const glm::vec3 n = glm::length(d.normal) > 0.0f ? d.normal : glm::normalize(v.normal);
        v.position = shader::displace_point(v.position, n, scene.displacement_height(v, d), s);
    }
    m.displacement.clear();  // displaced already
    mesh::compute_vertex_normals(m);
    m.name = scene.mesh_info.name + ".truth";
    return m;
}

TechniqueInfo truth_info() {
    TechniqueInfo i;
    i.id = "truth";
    i.display_name = "Ground truth (CPU-displaced mesh)";
    i.short_name = "Truth";
    i.explanation =
        "The mesh is subdivided finely on the CPU and every vertex is moved along its normal by the height map, "
        "p' = p + n*s*(h-1), the same convention every other technique models. Normals are recomputed from the "
        "displaced triangles, so silhouettes, occlusion and shading are those of real geometry. It is the reference "
        "every other pane's error is measured against, and it costs millions of triangles: what the techniques "
        "try to avoid.";
    i.params = {{.key = "density", .label = "Subdivision", .type = ParamType::Int, .default_value = 12, .min = 1, .max = 32,
                 .step = 1, .help = "subdivision factor of the scene mesh before displacement (plane: 16*density quads per side)"}};
    i.maps = kNeedsNoMaps;
    i.mesh_form = MeshForm::GroundTruth;
    i.is_ground_truth = true;
    return i;
}

std::unique_ptr<Technique> make_truth() {
    ShaderTechnique::Config c;
    c.info = truth_info();
    c.programs = {{.label = "technique.truth", .vertex = kMeshVertexShader, .fragment = "scene/shaded.frag"}};
    c.make_mesh = [](const TechniqueSceneData& scene, const ParamValues& v) {
        return make_displaced_truth_mesh(scene, v.get_int("density"));
    };
    c.mesh_key = [](const ParamValues& v) { return v.to_string(); };
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer
