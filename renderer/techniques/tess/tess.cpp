// SPDX-License-Identifier: MIT
// Tessellation displacement, uniform or adaptive (screen-space edge length), crack-free.
#include "renderer/techniques/shader_technique.h"

namespace relief::renderer {

TechniqueInfo tess_info() {
    TechniqueInfo i;
    i.id = "tess";
    i.display_name = "Tessellation displacement";
    i.short_name = "Tessellation";
    i.explanation =
        "The mesh is drawn as patches; the tessellator subdivides each one and the evaluation shader moves every "
        "new vertex by the height map. mode=adaptive picks each edge's level from its length on screen, so near "
        "triangles get more detail than far ones; because a level depends only on its edge's two end points, "
        "neighbouring patches agree and no cracks open. Normals come from the height map. Real silhouettes; the "
        "cost grows with the square of the level.";
    i.params = {
        {.key = "mode", .label = "Mode", .type = ParamType::Choice, .default_value = 0, .choices = {"uniform", "adaptive"},
         .help = "uniform level or adaptive by screen-space edge length"},
        {.key = "level", .label = "Level", .type = ParamType::Float, .default_value = 8, .min = 1, .max = 64, .step = 1,
         .help = "uniform mode: tessellation level of every edge"},
        {.key = "edge_pixels", .label = "Edge length (px)", .type = ParamType::Float, .default_value = 12, .min = 2, .max = 64,
         .step = 1, .help = "adaptive mode: target edge length on screen"},
        {.key = "max_level", .label = "Max level", .type = ParamType::Float, .default_value = 32, .min = 1, .max = 64, .step = 1,
         .help = "adaptive mode: the largest level used"},
    };
    i.maps = kNeedsHeight;
    i.mesh_form = MeshForm::Patches;
    return i;
}

std::unique_ptr<Technique> make_tess() {
    ShaderTechnique::Config c;
    c.info = tess_info();
    c.programs = {{.label = "technique.tess", .vertex = "techniques/common/patch.vert", .tess_control = "techniques/tess/tess.tesc",
                   .tess_eval = "techniques/tess/tess.tese", .fragment = "techniques/common/height_normal.frag"}};
    // Wireframe: a geometry stage after the evaluation stage hands on the generated triangles with numbered
    // corners (techniques/common/wire.glsl).
    c.wire_pass = ShaderTechnique::Config::WirePass{.geometry = "techniques/tess/wire.geom",
                                                    .fragment = "techniques/common/wire.frag"};
    // One vertex per corner, with its triangle's seam edges (TechniqueSceneData::make_patch_mesh).
    c.make_mesh = [](const TechniqueSceneData& scene, const ParamValues&) { return scene.make_patch_mesh(); };
    c.bindings = {{.key = "mode", .define = "TESS_ADAPTIVE"},
                  {.key = "level", .uniform = "u_tess_level"},
                  {.key = "edge_pixels", .uniform = "u_tess_edge_pixels"},
                  {.key = "max_level", .uniform = "u_tess_max_level"}};
    // Uniform: what the tessellator makes of a patch at that level. Adaptive: an upper bound (every edge at
    // max_level); the pane's GL_PRIMITIVES_GENERATED count says what was really drawn.
    c.amplification = [](const ParamValues& v) {
        const double level = v.get_choice("mode") == "uniform" ? v.get("level") : v.get("max_level");
        return double(triangle_patch_triangle_count(level));
    };
    c.max_patch_level = [](const ParamValues& v) {
        return v.get_choice("mode") == "uniform" ? v.get("level") : v.get("max_level");
    };
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer
