// SPDX-License-Identifier: MIT
#include "renderer/techniques/shader_technique.h"

#include "core/error.h"
#include "renderer/gl_context.h"
#include "renderer/pane_budget.h"

#include <algorithm>
#include <cmath>

namespace relief::renderer {

ParamUniforms::ParamUniforms(GLuint program, const std::vector<ParamBinding>& bindings) {
    for (const ParamBinding& b : bindings)
        if (!b.uniform.empty()) entries_.push_back({b.key, glGetUniformLocation(program, b.uniform.c_str())});
}

void ParamUniforms::apply(GLuint program, const ParamValues& values) const {
    for (const Entry& e : entries_) {
        if (e.location < 0) continue;  // not active in this variant
        const ParamSpec* spec = values.find(e.key);
        const double v = values.get(e.key);
        if (spec->type == ParamType::Float) glProgramUniform1f(program, e.location, float(v));
        else glProgramUniform1i(program, e.location, int(v));
    }
}

GLint ParamUniforms::location(const std::string& key) const {
    for (const Entry& e : entries_)
        if (e.key == key) return e.location;
    return -1;
}

ShaderTechnique::ShaderTechnique(Config config) : config_(std::move(config)), base_programs_(config_.programs) {
    const std::string& id = config_.info.id;
    for (const ParamBinding& b : config_.bindings) {
        const ParamSpec* p = config_.info.find_param(b.key);
        if (!p) throw Error(id + ": binding for undeclared parameter '" + b.key + "'");
        if (b.uniform.empty() == b.define.empty()) throw Error(id + "." + b.key + ": a binding sets a uniform or a define");
        if (!b.define.empty() && p->value_count() == 0)
            throw Error(id + "." + b.key + ": only bool and choice parameters can be defines");
    }
    // Variants in declaration order (the program labels and the catalog's order follow it).
    for (const ParamSpec& p : config_.info.params)
        if (!define_of(p.key).empty()) {
            variant_params_.push_back(&p);
            variant_count_ *= p.value_count();
        }
    expand_variants();
    if (config_.wire_pass) {
        // Twins after every program and variant: the wire program of program i is at wire_offset_ + i.
        wire_offset_ = config_.programs.size();
        for (size_t i = 0; i < wire_offset_; ++i) {
            ProgramDesc d = config_.programs[i];
            if (!config_.wire_pass->geometry.empty()) d.geometry = config_.wire_pass->geometry;
            if (!config_.wire_pass->fragment.empty()) d.fragment = config_.wire_pass->fragment;
            d.defines.insert(d.defines.end(), config_.wire_pass->defines.begin(), config_.wire_pass->defines.end());
            d.label += ".wire";
            config_.programs.push_back(std::move(d));
        }
    }
    if (config_.info.maps & kNeedsHeight) {
        // Twins of every program for packed heights: the twin of program i is at packed_offset_ + i.
        packed_offset_ = config_.programs.size();
        for (size_t i = 0; i < packed_offset_; ++i) {
            ProgramDesc d = config_.programs[i];
            d.defines.push_back("RELIEF_HEIGHT_PACKED 1");
            d.label += ".packed";
            config_.programs.push_back(std::move(d));
        }
    }
}

void ShaderTechnique::expand_variants() {
    if (variant_params_.empty()) return;
    std::vector<ProgramDesc> expanded;
    for (const ProgramDesc& base : config_.programs) {
        for (size_t combo = 0; combo < variant_count_; ++combo) {
            ProgramDesc d = base;
            size_t rest = combo;
            for (const ParamSpec* p : variant_params_) {
                const size_t n = p->value_count();
                const int value = int(rest % n);
                rest /= n;
                d.defines.push_back(define_of(p->key) + " " + std::to_string(value));
                d.label += "." + p->key + std::to_string(value);
            }
            expanded.push_back(std::move(d));
        }
    }
    config_.programs = std::move(expanded);
}

std::unique_ptr<ShaderTechnique> ShaderTechnique::with_define(const std::string& define,
                                                              const std::string& label_suffix) const {
    Config c = config_;
    c.programs = base_programs_;
    for (ProgramDesc& p : c.programs) p.defines.push_back(define), p.label += label_suffix;
    return std::make_unique<ShaderTechnique>(std::move(c));
}

std::string ShaderTechnique::define_of(const std::string& key) const {
    for (const ParamBinding& b : config_.bindings)
        if (b.key == key && !b.define.empty()) return b.define;
    return "";
}

size_t ShaderTechnique::program_index(const ParamValues& values, bool wire) const {
    const size_t base = config_.choose_program ? config_.choose_program(values) : 0;
    size_t combo = 0, stride = 1;
    for (const ParamSpec* p : variant_params_) {
        combo += size_t(values.get(p->key)) * stride;
        stride *= p->value_count();
    }
    return (wire ? wire_offset_ : 0) + base * variant_count_ + combo;
}

std::string ShaderTechnique::own_mesh_key(const std::string& scene_key, const ParamValues& values) const {
    // Scene, technique, values: two techniques whose values print alike must not take each other's mesh.
    std::string key = scene_key;
    key += '|';
    key += config_.info.id;
    key += '|';
    if (config_.mesh_key) key += config_.mesh_key(values);
    return key;
}

std::optional<Technique::PreparedMesh> ShaderTechnique::prepare_mesh(const TechniqueSceneData& scene, const ParamValues& values) const {
    if (!config_.make_mesh) return std::nullopt;
    return PreparedMesh{own_mesh_key(scene.cache_key, values), config_.make_mesh(scene, values)};
}

std::optional<std::string> ShaderTechnique::prepared_mesh_key(const TechniqueSceneData& scene, const ParamValues& values) const {
    if (!config_.make_mesh) return std::nullopt;
    return own_mesh_key(scene.cache_key, values);
}

const ShaderTechnique::OwnMesh* ShaderTechnique::find_own_mesh(const std::string& key) const {
    for (const OwnMesh& m : own_meshes_)
        if (m.key == key) return &m;
    return nullptr;
}

std::uint64_t ShaderTechnique::triangles_estimate(const TechniqueScene& scene, const ParamValues& values) const {
    std::uint64_t triangles = scene.gpu_mesh().triangle_count();
    if (config_.make_mesh) {
        const std::string key = own_mesh_key(scene.cache_key(), values);
        if (const OwnMesh* own = find_own_mesh(key)) triangles = own->mesh.triangle_count();
        else {
            if (!scene.has_prepared_mesh(key)) scene.add_prepared_mesh(key, config_.make_mesh(scene.data(), values));
            triangles = scene.data().prepared_meshes.at(key).triangle_count();
        }
    }
    const double amp = config_.amplification ? config_.amplification(values) : 1.0;
    return std::uint64_t(double(triangles) * amp + 0.5);
}

void ShaderTechnique::build(const ShaderLibrary& shaders) {
    library_ = shaders;
    built_.clear();
    built_.resize(config_.programs.size());
    const size_t eager = packed_offset_ > 0 ? packed_offset_ : config_.programs.size();
    for (size_t i = 0; i < eager; ++i) built_program(i);
    tess_vertex_limit_ = query_gl_info().max_tess_vertices_per_draw;
}

const ShaderTechnique::BuiltProgram& ShaderTechnique::built_program(size_t index) {
    std::optional<BuiltProgram>& slot = built_.at(index);
    if (!slot) {
        gl::Program program = library_->build(config_.programs.at(index));
        ParamUniforms uniforms(program.id(), config_.bindings);
        const SceneProgramUniforms scene_uniforms = prepare_scene_program(program.id());
        const GLint wire_color = glGetUniformLocation(program.id(), "u_wire_color");
        slot = BuiltProgram{std::move(program), std::move(uniforms), scene_uniforms, wire_color};
    }
    return *slot;
}

std::vector<std::string> ShaderTechnique::inactive_uniforms() const {
    std::vector<std::string> out;
    for (const ParamBinding& b : config_.bindings) {
        if (b.uniform.empty()) continue;
        bool active = false;
        for (const std::optional<BuiltProgram>& p : built_) active = active || (p && p->uniforms.location(b.key) >= 0);
        if (!active) out.push_back(b.key + " (" + b.uniform + ")");
    }
    return out;
}

std::uint64_t triangle_patch_vertex_bound(double level) {
    const std::uint64_t n = std::uint64_t(std::clamp(std::ceil(level), 1.0, 64.0));
    return n % 2 == 0 ? 3 * n * n / 4 + 3 * n / 2 + 1 : 3 * (n + 1) * (n + 1) / 4;
}

std::uint64_t triangle_patch_triangle_count(double level) {
    const std::uint64_t n = std::uint64_t(std::clamp(std::ceil(level), 1.0, 64.0));
    return n % 2 == 0 ? 3 * n * n / 2 : (3 * n * n - 1) / 2;
}

std::uint64_t patches_per_draw(double max_level, std::uint64_t vertex_limit, std::uint64_t patch_count) {
    if (vertex_limit == 0) return std::max<std::uint64_t>(patch_count, 1);
    return std::max<std::uint64_t>(1, vertex_limit / triangle_patch_vertex_bound(max_level));
}

DrawStats ShaderTechnique::draw(const DrawInputs& in) {
    if (built_.empty()) throw Error(config_.info.id + ": draw() before build()");
    const bool wire = in.wire_color.a > 0.0f;
    const bool wire_pass = wire && config_.wire_pass;  // its own program, filled; else polygon line mode
    const bool packed = packed_offset_ > 0 && in.scene.height_bits() > 16;
    const size_t index = program_index(in.params, wire_pass) + (packed ? packed_offset_ : 0);
    const BuiltProgram& built = built_program(index);
    const GLuint program = built.program.id();

    const GpuMesh* mesh = &in.scene.gpu_mesh();
    if (config_.make_mesh) {
        const std::string key = own_mesh_key(in.scene.cache_key(), in.params);
        auto it = std::find_if(own_meshes_.begin(), own_meshes_.end(), [&](const OwnMesh& m) { return m.key == key; });
        if (it == own_meshes_.end()) {
            // Made ahead (prepare_mesh, e.g. on the viewer's scene job) or here.
            std::optional<mesh::Mesh> prepared = in.scene.take_prepared_mesh(key);
            OwnMesh made{key, prepared ? GpuMesh(*prepared) : GpuMesh(config_.make_mesh(in.scene.data(), in.params)),
                         config_.mesh_note ? config_.mesh_note(in.scene.data(), in.params) : std::string()};
            if (own_meshes_.size() >= kOwnMeshesKept) own_meshes_.pop_back();  // the least recently drawn
            own_meshes_.insert(own_meshes_.begin(), std::move(made));
        } else {
            std::rotate(own_meshes_.begin(), it, it + 1);  // the last drawn first
        }
        mesh = &own_meshes_.front().mesh;
    }

    const double amp = config_.amplification ? config_.amplification(in.params) : 1.0;
    check_pane_budget(config_.info.id, mesh->triangle_count(), amp, pane_triangle_budget());  // before any GL work
    if (config_.fetches_per_pixel)
        check_pane_fetches(config_.info.id,
                           std::uint64_t(std::max(in.width, 0)) * std::uint64_t(std::max(in.height, 0)),
                           config_.fetches_per_pixel(in.params), pane_fetch_budget());
    before_draw(in, *mesh, program);
    in.scene.bind_uniforms(in.width, in.height);
    in.scene.bind_maps(program, config_.info.maps, built.scene_uniforms);
    built.uniforms.apply(program, in.params);
    PipelineState state = config_.state;
    const bool patches = config_.info.mesh_form == MeshForm::Patches;
    if (patches) state.patch_vertices = 3;
    if (wire) state.wireframe = !wire_pass, state.depth_write = false;
    apply(state);
    if (wire) {  // over the pane's own picture: its lines win the depth test against its own surface
        glDepthFunc(GL_LEQUAL);  // the wire pass's triangles are the picture's, at its very depth
        if (!wire_pass) {
            glEnable(GL_POLYGON_OFFSET_LINE);
            glPolygonOffset(-1.0f, -1.0f);
        }
    }
    glUseProgram(program);
    // Set on every draw: a program keeps its uniforms, and the next picture must not come out as lines' colour.
    glUniform4f(built.wire_color, in.wire_color.r, in.wire_color.g, in.wire_color.b, in.wire_color.a);
    if (patches && tess_vertex_limit_ > 0) {
        // Split so no draw generates more vertices than the driver indexes (see GlInfo).
        const double level = config_.max_patch_level ? config_.max_patch_level(in.params) : 64.0;
        const std::uint64_t count = mesh->triangle_count();
        const std::uint64_t step = patches_per_draw(level, tess_vertex_limit_, count);
        for (std::uint64_t first = 0; first < count; first += step)
            mesh->draw_range(GL_PATCHES, GLsizei(first * 3), GLsizei(std::min(step, count - first) * 3));
    } else {
        mesh->draw(patches ? GL_PATCHES : GL_TRIANGLES);
    }
    glUseProgram(0);
    glBindVertexArray(0);
    if (wire) {
        glDisable(GL_POLYGON_OFFSET_LINE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }

    DrawStats stats;
    stats.triangles_submitted = mesh->triangle_count();
    stats.triangles_drawn = std::uint64_t(double(stats.triangles_submitted) * amp + 0.5);
    if (config_.make_mesh) stats.note = own_meshes_.front().note;
    return stats;
}

}  // namespace relief::renderer
