// SPDX-License-Identifier: MIT
#pragma once
// The common shape of a technique: one or more programs (variants picked from the parameter values), the
// scene's maps bound, parameter uniforms set, one mesh drawn. Each technique unit fills a Config; the
// unusual parts (its own dense or displaced mesh, a triangle-count estimate) are hooks.
//
// The GL side of a technique's parameters lives here, not in its (GL-free) TechniqueInfo: each binding says
// which uniform a parameter sets or which define makes it a compile-time variant.
#include "renderer/gpu_mesh.h"
#include "renderer/pipeline_state.h"
#include "renderer/shader_loader.h"
#include "renderer/technique.h"
#include "renderer/technique_scene.h"

#include <functional>
#include <optional>

namespace relief::renderer {

/// How one parameter reaches the shaders: exactly one of
/// - `uniform`: the GLSL uniform it sets before each draw (float for Float, int for Int/Bool/Choice);
/// - `define`: (Bool/Choice only) a compile-time variant: every value gets its own program built with
///   `#define <define> <value index>` (the program catalog lists them all); no run-time switch.
/// A parameter with no binding is used on the CPU side only (mesh density, the amplification estimate).
struct ParamBinding {
    std::string key{};
    std::string uniform{};
    std::string define{};
};

/// The uniform locations of the bound parameters in one built program, looked up once.
class ParamUniforms {
public:
    ParamUniforms() = default;
    ParamUniforms(GLuint program, const std::vector<ParamBinding>& bindings);
    /// Sets each active uniform from `values` (glProgramUniform*).
    void apply(GLuint program, const ParamValues& values) const;
    /// The binding's location in this program (-1: not active here, e.g. optimised out in this variant).
    GLint location(const std::string& key) const;

private:
    struct Entry {
        std::string key;
        GLint location = -1;
    };
    std::vector<Entry> entries_;
};

class ShaderTechnique : public Technique {
public:
    struct Config {
        TechniqueInfo info;
        std::vector<ProgramDesc> programs;
        std::vector<ParamBinding> bindings;  ///< keys of info.params (checked by the constructor)
        /// Which program to use for these values (default: the first).
        std::function<size_t(const ParamValues&)> choose_program;
        PipelineState state{};
        /// For MeshForm::Dense / GroundTruth: makes the mesh to draw from the scene and the values (CPU only:
        /// prepare_mesh may run it on another thread); it is cached until mesh_key(scene, values) changes.
        std::function<mesh::Mesh(const TechniqueSceneData&, const ParamValues&)> make_mesh;
        std::function<std::string(const ParamValues&)> mesh_key;
        /// Triangles rasterised per submitted triangle (GS/tessellation amplification); default 1.
        std::function<double(const ParamValues&)> amplification;
        /// For MeshForm::Patches: the largest tessellation level any edge may get with these values (so
        /// draws can be split under the driver's per-draw vertex limit, GlInfo::max_tess_vertices_per_draw).
        std::function<double(const ParamValues&)> max_patch_level;
        /// Height/cone-map reads per covered pixel at worst (a march at its step limit), for the pane's fetch
        /// budget (renderer/pane_budget.h); unset: a few reads a pixel, not estimated.
        std::function<double(const ParamValues&)> fetches_per_pixel;
        /// For make_mesh techniques: a line for the label about the mesh these values make (DrawStats::note),
        /// worked out when the mesh is (re)made.
        std::function<std::string(const TechniqueSceneData&, const ParamValues&)> mesh_note;
        /// The wire pass (DrawInputs::wire_color) of a pipeline with a geometry or tessellation stage: every
        /// program gets a twin (label + ".wire") with these stages replaced where given and these defines added,
        /// drawn filled: it keeps only the pixels on its triangles' edges (techniques/common/wire.glsl, where
        /// it says why not polygon line mode). Unset: the programs themselves in polygon line mode.
        struct WirePass {
            std::string geometry{}, fragment{};
            std::vector<std::string> defines{};
        };
        std::optional<WirePass> wire_pass;
    };

    /// Expands config.programs by every combination of the `define` bindings. A binding naming no declared
    /// parameter, or a define on a Float/Int parameter, is a logic error (throws relief::Error naming it).
    explicit ShaderTechnique(Config config);
    /// The same technique with `define` added to every program and `label_suffix` to its label: a debug
    /// variant drawn exactly like it (the fetch-count view's PARALLAX_FETCH_VIEW, renderer/fetch_view.h).
    std::unique_ptr<ShaderTechnique> with_define(const std::string& define, const std::string& label_suffix) const;
    const TechniqueInfo& info() const override { return config_.info; }
    std::vector<ProgramDesc> programs() const override { return config_.programs; }
    const std::vector<ParamBinding>& bindings() const { return config_.bindings; }
    void build(const ShaderLibrary& shaders) override;
    DrawStats draw(const DrawInputs& inputs) override;
    std::optional<PreparedMesh> prepare_mesh(const TechniqueSceneData& scene, const ParamValues& values) const override;
    std::optional<std::string> prepared_mesh_key(const TechniqueSceneData& scene, const ParamValues& values) const override;
    std::uint64_t triangles_estimate(const TechniqueScene& scene, const ParamValues& values) const override;

    /// After build(): the bound uniforms that are active in no program variant (a misspelt name, or a
    /// uniform the shaders never read). The shader test requires none.
    std::vector<std::string> inactive_uniforms() const;

protected:
    /// Called by draw() after the mesh is ready and within budget, before the scene's uniforms and maps are
    /// bound and the pipeline state is applied: a pre-pass (the truth's shadow map) may draw elsewhere here if it
    /// restores the framebuffer and viewport it found. `program` is the one draw() will use.
    virtual void before_draw(const DrawInputs& inputs, const GpuMesh& mesh, GLuint program) {
        (void)inputs, (void)mesh, (void)program;
    }

private:
    /// The program for `values`; `wire`: its wire-pass twin (Config::wire_pass).
    size_t program_index(const ParamValues& values, bool wire = false) const;
    void expand_variants();  ///< config_.programs by every combination of the define bindings
    std::string define_of(const std::string& key) const;  ///< "" when `key` is not a define
    std::string own_mesh_key(const std::string& scene_key, const ParamValues& values) const;
    Config config_;
    std::vector<ProgramDesc> base_programs_;        ///< config_.programs before the variants were expanded
    std::vector<const ParamSpec*> variant_params_;  ///< params with a define, in declaration order
    size_t variant_count_ = 1;                      ///< product of their value counts
    size_t wire_offset_ = 0;  ///< with a wire pass: where the wire twins start in config_.programs (0: none)
    /// Where the packed-height twins start in config_.programs (0: none, the technique reads no heights).
    /// A scene whose heights are packed (24/32 bits, surface.glsl's RELIEF_HEIGHT_PACKED) is drawn with them.
    size_t packed_offset_ = 0;
    struct BuiltProgram {
        gl::Program program;
        ParamUniforms uniforms;
        SceneProgramUniforms scene_uniforms;
        GLint wire_color = -1;  ///< u_wire_color (-1: not active there)
    };
    /// Per config_.programs; the packed-height twins are built on first use (most scenes have 16-bit heights).
    std::vector<std::optional<BuiltProgram>> built_;
    std::optional<ShaderLibrary> library_;  ///< what build() was given, for the twins built later
    const BuiltProgram& built_program(size_t index);
    /// The meshes of its own drawn lately, the last drawn first: two panes of one technique with different
    /// meshes (VS at two densities, the truth of two scenes) drawn in turn each frame would otherwise remake
    /// one mesh per draw. At most kOwnMeshesKept.
    struct OwnMesh {
        std::string key;
        GpuMesh mesh;
        std::string note;
    };
    static constexpr size_t kOwnMeshesKept = 4;
    std::vector<OwnMesh> own_meshes_;
    const OwnMesh* find_own_mesh(const std::string& key) const;
    std::uint64_t tess_vertex_limit_ = 0;  ///< GlInfo::max_tess_vertices_per_draw at build()
};

/// Most vertices the tessellator generates for one triangle patch whose levels are at most `level`
/// (equal spacing rounds up): inner level n gives rings of 3n, 3(n-2), ... points, 3n^2/4 + 3n/2 + 1 in all
/// for even n, 3(n+1)^2/4 for odd n; outer levels <= n only lower the outer ring.
std::uint64_t triangle_patch_vertex_bound(double level);
/// Triangles the tessellator makes of one triangle patch with every level `level` (rounded up): 3n^2/2 for
/// even n, (3n^2 - 1)/2 for odd n (ring by ring: 3(2n - 2) + ... between rings, 1 or 6 in the middle).
std::uint64_t triangle_patch_triangle_count(double level);
/// Patches per draw call that keep a draw under `vertex_limit` generated vertices (0 = no limit: all).
std::uint64_t patches_per_draw(double max_level, std::uint64_t vertex_limit, std::uint64_t patch_count);

/// The vertex stage most techniques share (scene/mesh.vert: world position, normal, uv, tangent).
inline constexpr const char* kMeshVertexShader = "scene/mesh.vert";

}  // namespace relief::renderer
