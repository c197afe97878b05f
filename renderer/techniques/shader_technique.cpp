// SPDX-License-Identifier: MIT
#include "renderer/techniques/shader_technique.h"

#include "core/error.h"

namespace relief::renderer {

ShaderTechnique::ShaderTechnique(Config config) : config_(std::move(config)) {}

void ShaderTechnique::build(const ShaderLibrary& shaders) {
    built_.clear();
    for (const ProgramDesc& desc : config_.programs) built_.push_back(shaders.build(desc));
}

DrawStats ShaderTechnique::draw(const DrawInputs& in) {
    if (built_.empty()) throw Error(config_.info.id + ": draw() before build()");
    const size_t index = config_.choose_program ? config_.choose_program(in.params) : 0;
    const GLuint program = built_.at(index).id();

    const GpuMesh* mesh = &in.scene.gpu_mesh();
    if (config_.make_mesh) {
        const std::string key = in.scene.cache_key() + "|" + (config_.mesh_key ? config_.mesh_key(in.params) : "");
        if (!own_mesh_ || key != own_mesh_key_) {
            own_mesh_ = GpuMesh(config_.make_mesh(in.scene, in.params));
            own_mesh_key_ = key;
        }
        mesh = &own_mesh_;
    }

    in.scene.bind_uniforms(in.width, in.height);
    in.scene.bind_maps(program, config_.info.maps);
    in.params.apply_uniforms(program);
    PipelineState state = config_.state;
    const bool patches = config_.info.mesh_form == MeshForm::Patches;
    if (patches) state.patch_vertices = 3;
    apply(state);
    glUseProgram(program);
    mesh->draw(patches ? GL_PATCHES : GL_TRIANGLES);
    glUseProgram(0);
    glBindVertexArray(0);

    DrawStats stats;
    stats.triangles_submitted = mesh->triangle_count();
    const double amp = config_.amplification ? config_.amplification(in.params) : 1.0;
    stats.triangles_drawn = std::uint64_t(double(stats.triangles_submitted) * amp + 0.5);
    return stats;
}

}  // namespace relief::renderer
