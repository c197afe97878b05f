// SPDX-License-Identifier: MIT
#pragma once
// The common shape of a technique: one or more programs (variants picked from the parameter values), the
// scene's maps bound, parameter uniforms set, one mesh drawn. Each technique unit fills a Config; the
// unusual parts (its own dense or displaced mesh, a triangle-count estimate) are hooks.
#include "renderer/gpu_mesh.h"
#include "renderer/pipeline_state.h"
#include "renderer/technique.h"
#include "renderer/technique_scene.h"

#include <functional>

namespace relief::renderer {

class ShaderTechnique : public Technique {
public:
    struct Config {
        TechniqueInfo info;
        std::vector<ProgramDesc> programs;
        /// Which program to use for these values (default: the first).
        std::function<size_t(const ParamValues&)> choose_program;
        PipelineState state{};
        /// For MeshForm::Dense / GroundTruth: makes the mesh to draw from the scene and the values (CPU only:
        /// prepare_mesh may run it on another thread); it is cached until mesh_key(scene, values) changes.
        std::function<mesh::Mesh(const TechniqueSceneData&, const ParamValues&)> make_mesh;
        std::function<std::string(const ParamValues&)> mesh_key;
        /// Triangles rasterised per submitted triangle (GS/tessellation amplification); default 1.
        std::function<double(const ParamValues&)> amplification;
    };

    /// Expands config.programs by every combination of the info's `define` parameters.
    explicit ShaderTechnique(Config config);
    const TechniqueInfo& info() const override { return config_.info; }
    std::vector<ProgramDesc> programs() const override { return config_.programs; }
    void build(const ShaderLibrary& shaders) override;
    DrawStats draw(const DrawInputs& inputs) override;
    std::optional<PreparedMesh> prepare_mesh(const TechniqueSceneData& scene, const ParamValues& values) const override;
    std::optional<std::string> prepared_mesh_key(const TechniqueSceneData& scene, const ParamValues& values) const override;

private:
    size_t program_index(const ParamValues& values) const;
    std::string own_mesh_key(const std::string& scene_key, const ParamValues& values) const;
    Config config_;
    size_t base_program_count_ = 0;
    std::vector<const ParamSpec*> variant_params_;  ///< params with a define, in declaration order
    size_t variant_count_ = 1;                      ///< product of their value counts
    std::vector<gl::Program> built_;
    GpuMesh own_mesh_;
    std::string own_mesh_key_;
};

/// The vertex stage most techniques share (scene/mesh.vert: world position, normal, uv, tangent).
inline constexpr const char* kMeshVertexShader = "scene/mesh.vert";

}  // namespace relief::renderer
