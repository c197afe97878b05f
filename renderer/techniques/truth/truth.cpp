// SPDX-License-Identifier: MIT
// Ground truth: the mesh really displaced on the CPU at the height map's own resolution, shaded with its own
// (displaced) normals, optionally self-shadowed by a shadow map of the same displaced mesh.
#include "renderer/techniques/truth/truth.h"

#include "renderer/text_overlay.h"

#include "mesh/edge_refine.h"
#include "mesh/subdivision.h"
#include "mesh/tangents.h"
#include "renderer/pane_budget.h"
#include "renderer/techniques/shader_technique.h"
#include "shaders/common/height_convention.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>

namespace relief::renderer {

namespace {

/// Area and longest edge of each scene triangle in height texels (the map repeats every uv unit, so a uv unit
/// is width x height texels).
struct TriangleTexels {
    std::vector<double> area, longest_edge;
    double total = 0;
};

TriangleTexels measure_texels(const TechniqueSceneData& scene) {
    const mesh::Mesh& m = scene.cpu_mesh;
    const glm::dvec2 per_uv(scene.heights.width, scene.heights.height);
    TriangleTexels t;
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
        const glm::dvec2 a = glm::dvec2(m.vertices[m.indices[i]].uv) * per_uv;
        const glm::dvec2 b = glm::dvec2(m.vertices[m.indices[i + 1]].uv) * per_uv;
        const glm::dvec2 c = glm::dvec2(m.vertices[m.indices[i + 2]].uv) * per_uv;
        const glm::dvec2 e1 = b - a, e2 = c - a;
        const double area = 0.5 * std::abs(e1.x * e2.y - e1.y * e2.x);
        t.area.push_back(area);
        t.longest_edge.push_back(std::max({glm::length(e1), glm::length(e2), glm::length(c - b)}));
        t.total += area;
    }
    return t;
}

/// Levels giving about one vertex per `spacing` texels: a level-n triangle has about n²/2 vertices of its own,
/// and its longest edge (slivers) gets a vertex at least every sqrt(2 * spacing) texels.
std::vector<int> levels_for(const TriangleTexels& t, double spacing) {
    std::vector<int> levels(t.area.size());
    for (size_t i = 0; i < levels.size(); ++i) {
        const double by_area = std::ceil(std::sqrt(2.0 * t.area[i] / spacing));
        const double by_edge = std::ceil(t.longest_edge[i] / std::sqrt(2.0 * spacing));
        levels[i] = int(std::clamp(std::max(by_area, by_edge), 1.0, 8192.0));
    }
    return levels;
}

std::string format(const char* fmt, double a) {
    char buf[96];
    std::snprintf(buf, sizeof buf, fmt, a);
    return buf;
}

}  // namespace

TruthSampling plan_truth_sampling(const TechniqueSceneData& scene, const ParamValues& v) {
    TruthSampling plan;
    const TriangleTexels texels = measure_texels(scene);
    plan.edges = mesh::triangle_edges(scene.cpu_mesh);
    plan.texels = texels.total;
    plan.texels_per_vertex_asked = v.get("texels_per_vertex");
    plan.memory_budget = std::uint64_t(v.get_int("memory_mb")) << 20;
    const std::uint64_t min_triangles = std::uint64_t(v.get("min_triangles"));
    const std::uint64_t triangle_budget = pane_triangle_budget();  // 0: none

    double spacing = plan.texels_per_vertex_asked;
    mesh::AdaptiveCount count;
    const auto recount = [&] {
        plan.levels = levels_for(texels, spacing);
        // The built-in meshes are uniform in uv: one level everywhere (n² per triangle, as their VS mesh).
        if (scene.builtin && !plan.levels.empty())
            std::fill(plan.levels.begin(), plan.levels.end(),
                      *std::max_element(plan.levels.begin(), plan.levels.end()));
        count = mesh::count_adaptive(scene.cpu_mesh, plan.edges, plan.levels);
    };
    const auto bytes = [&] { return count.vertices * kTruthBytesPerVertex + count.triangles * kTruthBytesPerTriangle; };
    recount();
    // Finer until the mesh has the finest displacement pane's triangles (levels are whole numbers: a few rounds).
    for (int round = 0; round < 24 && count.triangles < min_triangles; ++round) {
        spacing *= std::clamp(double(count.triangles) / double(min_triangles), 0.25, 0.97);
        recount();
    }
    // Coarser until it fits both budgets.
    for (int round = 0; round < 40; ++round) {
        const double over_memory = double(bytes()) / double(std::max<std::uint64_t>(plan.memory_budget, 1));
        const double over_triangles = triangle_budget ? double(count.triangles) / double(triangle_budget) : 0.0;
        if (over_memory <= 1.0 && over_triangles <= 1.0) break;
        plan.bound = over_memory >= over_triangles ? "memory budget " + std::to_string(v.get_int("memory_mb")) + " MB"
                                                   : "pane budget " + count_text(triangle_budget) + " tris";
        spacing *= std::clamp(std::max(over_memory, over_triangles) * 1.03, 1.03, 4.0);
        recount();
    }
    plan.triangles = plan.uniform_triangles = count.triangles;
    plan.vertices = count.vertices;
    plan.bytes = bytes();
    plan.texels_per_vertex = plan.vertices ? plan.texels / double(plan.vertices) : 0.0;
    return plan;
}

std::string truth_sampling_note(const TruthSampling& plan) {
    std::string note = count_text(plan.triangles) + " tris, " + format("%.2f texel/vertex", plan.texels_per_vertex);
    if (plan.refine_rounds > 0 && plan.uniform_triangles > 0)
        note += "; refined x" + std::to_string(plan.refine_rounds) +
                format(": +%.0f%% tris", 100.0 * (double(plan.triangles) - double(plan.uniform_triangles)) /
                                             double(plan.uniform_triangles));
    if (!plan.bound.empty()) note += "; " + plan.bound + (plan.refinement_bound ? " stops refining" : " binds");
    return note;
}

namespace {
/// v turned by the rotation that takes unit a to unit b (Rodrigues; v unchanged when a and b are opposite,
/// which only a broken mesh gives: a facet facing away from its own shading normals).
glm::vec3 rotate_as(glm::vec3 a, glm::vec3 b, glm::vec3 v) {
    const glm::vec3 c = glm::cross(a, b);
    const float d = glm::dot(a, b);
    if (d <= -0.999f) return v;
    return v * d + glm::cross(c, v) + c * (glm::dot(c, v) / (1.0f + d));
}

std::atomic<std::uint64_t> meshes_made{0};  ///< truth_meshes_made()
}  // namespace

std::uint64_t truth_meshes_made() { return meshes_made.load(); }

TruthMesh make_truth_mesh(const TechniqueSceneData& scene, const ParamValues& values) {
    ++meshes_made;
    TruthSampling plan = plan_truth_sampling(scene, values);
    // Subdivided as the dense meshes are (TechniqueSceneData::make_mesh: linear, the base's displacement data
    // interpolated), so the truth is the surface tessellation converges to.
    std::vector<std::uint32_t> positions;  // the refinement's edges by position, without searching a million points
    mesh::Mesh m = mesh::subdivide_adaptive(scene.cpu_mesh, plan.edges, plan.levels, &positions);
    scene.agree_seams(m);
    // Then finer where the height bends between a triangle's corners more than `refine_tolerance` (in height
    // units, as the map stores them): a vertex per texel samples every texel, but the GPU's bilinear height has
    // its kinks and steps between texel centres, which straight edges a texel long cut across. The midpoints are
    // interpolated as the subdivision's points are (seam data too), so this samples the same surface, finer;
    // rounds stop before one would leave the budgets the uniform part was fitted to.
    const std::uint64_t triangle_budget = pane_triangle_budget();
    const auto over = [&](std::uint64_t triangles, std::uint64_t vertices) {
        const double memory = double(vertices * kTruthBytesPerVertex + triangles * kTruthBytesPerTriangle) /
                              double(std::max<std::uint64_t>(plan.memory_budget, 1));
        return std::pair{memory, triangle_budget ? double(triangles) / double(triangle_budget) : 0.0};
    };
    mesh::EdgeRefineOptions refine;
    refine.max_rounds = values.get_int("refine_rounds");
    refine.tolerance = values.get_float("refine_tolerance");
    refine.fits = [&](std::uint64_t triangles, std::uint64_t vertices) {
        const auto [memory, tris] = over(triangles, vertices);
        return memory <= 1.0 && tris <= 1.0;
    };
    const mesh::EdgeRefineReport refined = mesh::refine_edges(
        m, [&](const mesh::Vertex& v, const mesh::DisplacementVertex& d) { return scene.displacement_height(v, d); },
        refine, std::move(positions));
    plan.refine_rounds = refined.rounds;
    plan.refined_edges = refined.edges_split;
    plan.triangles = m.triangle_count();
    plan.vertices = m.vertices.size();
    plan.bytes = plan.vertices * kTruthBytesPerVertex + plan.triangles * kTruthBytesPerTriangle;
    plan.texels_per_vertex = plan.vertices ? plan.texels / double(plan.vertices) : 0.0;
    if (refined.stopped_by_budget && plan.bound.empty()) {
        const auto [memory, tris] = over(refined.refused_triangles, refined.refused_vertices);
        plan.bound = memory >= tris ? "memory budget " + std::to_string(values.get_int("memory_mb")) + " MB"
                                    : "pane budget " + count_text(triangle_budget) + " tris";
        plan.refinement_bound = true;
    }
    // The shading normals before displacement (the base's, interpolated) and the facets' own.
    const std::vector<mesh::Vertex> base = m.vertices;
    mesh::compute_vertex_normals(m);
    std::vector<glm::vec3> base_facet_normal(m.vertices.size());
    for (size_t i = 0; i < m.vertices.size(); ++i) base_facet_normal[i] = m.vertices[i].normal;
    const float s = scene.height_scale();
    // Along the shared displacement normal by the seam-consistent height (mesh/displacement.h), as the
    // displacement techniques do: the copies of a split vertex stay together.
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        mesh::Vertex& vtx = m.vertices[i];
        const mesh::DisplacementVertex& d = m.displacement[i];
        const glm::vec3 n = glm::length(d.normal) > 0.0f ? d.normal : glm::normalize(base[i].normal);
        vtx.position = shader::displace_point(base[i].position, n, scene.displacement_height(base[i], d), s);
    }
    m.displacement.clear();  // displaced already
    m.displacement.shrink_to_fit();
    // Shading normals: what displacement turned the facets by, applied to the base's smooth normals. The base
    // mesh's facets stand for the smooth surface its normals describe, and every pane shades with those; the
    // triangles' own normals alone would add the facets' shading to every pane's error (a flat height map
    // would not give the truth Phong's image).
    mesh::compute_vertex_normals(m);
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        const glm::vec3 smooth = glm::normalize(base[i].normal);
        m.vertices[i].normal = glm::normalize(rotate_as(base_facet_normal[i], smooth, m.vertices[i].normal));
    }
    m.name = scene.mesh_info.name + ".truth";
    return {std::move(m), std::move(plan)};
}

ParamValues truth_values_at_least(const ParamValues& truth_values, std::uint64_t finest_triangles) {
    ParamValues v = truth_values;
    const ParamSpec* spec = v.find("min_triangles");
    if (spec && double(finest_triangles) > v.get("min_triangles"))
        v.set("min_triangles", std::min(double(finest_triangles), spec->max));
    return v;
}

TechniqueInfo truth_info() {
    TechniqueInfo i;
    i.id = "truth";
    i.display_name = "Ground truth (CPU-displaced mesh)";
    i.short_name = "Truth";
    i.explanation =
        "The mesh is subdivided on the CPU until it has about one vertex per height-map texel (each triangle by its "
        "own area in texels, so a 12-triangle box gets as many vertices as a dense one), then refined where the "
        "height bends between a triangle's corners: an edge whose midpoint height is more than refine_tolerance off "
        "the mean of its ends is split (both sides of a seam alike, so nothing cracks), which catches the bilinear "
        "height's kinks and the bricks' edges that straight edges a texel long cut across. Every vertex is moved "
        "along its normal by the height map, p' = p + n*s*(h-1), the same convention every other technique models. "
        "Normals are recomputed from the displaced triangles, so silhouettes, occlusion and shading are those of real "
        "geometry; with shadows on, a shadow map of that same geometry seen from the light darkens what it hides. It "
        "is the reference every other pane's error is measured against (never coarser than the finest displacement "
        "pane beside it), and it costs millions of triangles: what the techniques try to avoid.";
    i.params = {
        {.key = "texels_per_vertex",
         .label = "Texels per vertex",
         .type = ParamType::Float,
         .default_value = 1.0,
         .min = 0.25,
         .max = 4096,
         .step = 0.25,
         .help =
             "height-map texels per vertex of the displaced mesh (1: one vertex per texel; larger is coarser and faster)"},
        {.key = "min_triangles",
         .label = "Min triangles",
         .type = ParamType::Int,
         .default_value = 0,
         .min = 0,
         .max = 1e9,
         .step = 1000,
         .help = "at least this many triangles (a comparison raises it to its finest displacement pane's)"},
        {.key = "memory_mb",
         .label = "Memory budget (MB)",
         .type = ParamType::Int,
         .default_value = 256,
         .min = 8,
         .max = 8192,
         .step = 8,
         .help = "largest CPU size of the mesh while it is made; the label says when it binds"},
        {.key = "refine_tolerance",
         .label = "Refine tolerance",
         .type = ParamType::Float,
         .default_value = 0.005,
         .min = 0.001,
         .max = 1,
         .step = 0.001,
         .help = "split an edge where the height at its midpoint is this far (height units, 0..1) from its ends' mean"},
        {.key = "refine_rounds",
         .label = "Refine rounds",
         .type = ParamType::Int,
         .default_value = 1,
         .min = 0,
         .max = 4,
         .step = 1,
         .help = "rounds of splitting edges where the height bends (0: the uniform texels_per_vertex mesh alone)"},
        {.key = "shadows",
         .label = "Self-shadowing",
         .type = ParamType::Bool,
         .default_value = 0,
         .help = "shadow map of the displaced mesh from the light (compared with the techniques' self-shadowing)"},
        {.key = "shadow_size",
         .label = "Shadow map size",
         .type = ParamType::Int,
         .default_value = 2048,
         .min = 256,
         .max = 8192,
         .step = 256,
         .help = "shadow map texels per side"},
    };
    i.maps = kNeedsNoMaps;
    i.mesh_form = MeshForm::GroundTruth;
    i.is_ground_truth = true;
    return i;
}

namespace {

/// Self-shadowing by a shadow map rather than CPU ray casting: the parallax family's shadow rays are per pixel
/// and follow the light every frame (the viewer moves it), and so does a depth pass of the displaced mesh from
/// the light; rays cast on the CPU would be per vertex and redone for every light direction. The map is fitted
/// to the mesh's bounds (orthographic for a directional light, a perspective cone for a point light); a normal
/// offset of 1.5 shadow texels plus a slope-scaled polygon offset keep lit surfaces from shadowing themselves.
class TruthTechnique final : public ShaderTechnique {
public:
    using ShaderTechnique::ShaderTechnique;

    std::vector<ProgramDesc> programs() const override {
        std::vector<ProgramDesc> p = ShaderTechnique::programs();
        p.push_back(depth_desc());
        return p;
    }
    void build(const ShaderLibrary& shaders) override {
        ShaderTechnique::build(shaders);
        depth_program_ = shaders.build(depth_desc());
        depth_light_matrix_ = glGetUniformLocation(depth_program_.id(), "u_light_matrix");
    }

protected:
    void before_draw(const DrawInputs& in, const GpuMesh& mesh, GLuint program) override {
        if (!in.params.get_bool("shadows")) return;
        const int size = in.params.get_int("shadow_size");
        if (!shadow_map_ || size != shadow_size_) {
            shadow_map_ = gl::create_texture(GL_TEXTURE_2D, "truth.shadow_map");
            glTextureStorage2D(shadow_map_.id(), 1, GL_DEPTH_COMPONENT32F, size, size);
            glTextureParameteri(shadow_map_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTextureParameteri(shadow_map_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTextureParameteri(shadow_map_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTextureParameteri(shadow_map_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
            glTextureParameteri(shadow_map_.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
            glTextureParameteri(shadow_map_.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
            framebuffer_ = gl::create_framebuffer("truth.shadow_pass");
            glNamedFramebufferTexture(framebuffer_.id(), GL_DEPTH_ATTACHMENT, shadow_map_.id(), 0);
            glNamedFramebufferDrawBuffer(framebuffer_.id(), GL_NONE);
            glNamedFramebufferReadBuffer(framebuffer_.id(), GL_NONE);
            shadow_size_ = size;
        }
        // The light's view of the mesh's bounds (displacement moves points inward by at most s; the Phong
        // curving bulges a little outward).
        const SceneView& view = in.scene.view();
        const mesh::Bounds b = mesh::compute_bounds(in.scene.cpu_mesh());
        const glm::vec3 center = glm::vec3(view.model * glm::vec4(b.center(), 1.0f));
        const float radius =
            0.5f * glm::length(glm::vec3(view.model * glm::vec4(b.extent(), 0.0f))) * 1.05f + in.scene.height_scale();
        glm::mat4 light_matrix(1.0f);
        float texel_world = 2.0f * radius / float(size);
        const auto up_for = [](glm::vec3 d) { return std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0); };
        if (!view.light.is_point) {
            const glm::vec3 l = glm::normalize(view.light.direction);
            light_matrix = glm::ortho(-radius, radius, -radius, radius, 0.0f, 4.0f * radius) *
                           glm::lookAt(center + l * (2.0f * radius), center, up_for(l));
        } else {
            const glm::vec3 to_center = center - view.light.position;
            const float d = glm::length(to_center);
            if (d <= radius * 1.01f) return;  // the light inside the bounds: one map cannot see every side; unshadowed
            const float half = std::asin(radius / d);
            light_matrix = glm::perspective(2.0f * half, 1.0f, d - radius, d + radius) *
                           glm::lookAt(view.light.position, center, up_for(to_center / d));
            texel_world = 2.0f * radius / float(size);  // at the near side of the bounds, about
        }

        GLint previous_fb = 0, viewport[4] = {0, 0, 0, 0};
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fb);
        glGetIntegerv(GL_VIEWPORT, viewport);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
        glViewport(0, 0, size, size);
        in.scene.bind_uniforms(size, size);  // the object block (model matrix)
        PipelineState depth_only;
        depth_only.cull_back_faces = false;  // open meshes (the plane) cast shadows from either side
        apply(depth_only);
        glDepthMask(GL_TRUE);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.5f, 2.0f);
        glProgramUniformMatrix4fv(depth_program_.id(), depth_light_matrix_, 1, GL_FALSE, &light_matrix[0][0]);
        glUseProgram(depth_program_.id());
        mesh.draw(GL_TRIANGLES);
        glUseProgram(0);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous_fb));
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);

        glBindTextureUnit(RELIEF_TEX_SHADOW, shadow_map_.id());
        glProgramUniformMatrix4fv(program, glGetUniformLocation(program, "u_light_matrix"), 1, GL_FALSE,
                                  &light_matrix[0][0]);
        glProgramUniform1f(program, glGetUniformLocation(program, "u_shadow_normal_offset"), 1.5f * texel_world);
        glProgramUniform1f(program, glGetUniformLocation(program, "u_shadow_texel"), 1.0f / float(size));
    }

private:
    static ProgramDesc depth_desc() {
        return {.label = "technique.truth.shadow_depth",
                .vertex = "techniques/truth/shadow_depth.vert",
                .fragment = "techniques/truth/shadow_depth.frag"};
    }
    gl::Program depth_program_;
    GLint depth_light_matrix_ = -1;
    gl::Texture shadow_map_;
    gl::Framebuffer framebuffer_;
    int shadow_size_ = 0;
};

/// The shadow settings do not change the mesh.
std::string truth_mesh_key(const ParamValues& v) {
    std::string key;
    for (const char* k : {"texels_per_vertex", "min_triangles", "memory_mb", "refine_tolerance", "refine_rounds"})
        key += format("%.17g,", v.get(k));
    return key + std::to_string(pane_triangle_budget());
}
std::string note_key(const TechniqueSceneData& scene, const ParamValues& v) {
    return scene.cache_key + "|" + truth_mesh_key(v);
}

/// The label's note of each mesh made, by the key that makes it: the refinement's counts are known only once the
/// mesh is made, possibly on another thread (prepare_mesh) and long before draw() asks for the note.
std::mutex notes_mutex;
std::map<std::string, std::string> notes;
void remember_note(const std::string& key, std::string note) {
    const std::lock_guard lock(notes_mutex);
    if (notes.size() > 256) notes.clear();  // a few bytes each; only a long viewer session gets here
    notes[key] = std::move(note);
}
std::optional<std::string> remembered_note(const std::string& key) {
    const std::lock_guard lock(notes_mutex);
    const auto it = notes.find(key);
    return it == notes.end() ? std::nullopt : std::optional<std::string>(it->second);
}

}  // namespace

std::unique_ptr<Technique> make_truth() {
    ShaderTechnique::Config c;
    c.info = truth_info();
    c.programs = {{.label = "technique.truth", .vertex = kMeshVertexShader, .fragment = "techniques/truth/truth.frag"}};
    c.bindings = {{.key = "shadows", .define = "TRUTH_SHADOWS"}};
    c.make_mesh = [](const TechniqueSceneData& scene, const ParamValues& v) {
        TruthMesh made = make_truth_mesh(scene, v);
        remember_note(note_key(scene, v), truth_sampling_note(made.sampling));
        return std::move(made.mesh);
    };
    c.mesh_key = truth_mesh_key;
    c.mesh_note = [](const TechniqueSceneData& scene, const ParamValues& v) {
        if (std::optional<std::string> note = remembered_note(note_key(scene, v))) return *note;
        return truth_sampling_note(make_truth_mesh(scene, v).sampling);  // forgotten: made again to say what it is
    };
    return std::make_unique<TruthTechnique>(std::move(c));
}

}  // namespace relief::renderer
