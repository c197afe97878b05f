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
        {"mode", "Mode", ParamType::Choice, 0, 0, 1, 1, "uniform level or adaptive by screen-space edge length",
         "", {"uniform", "adaptive"}, "TESS_ADAPTIVE"},
        {"level", "Level", ParamType::Float, 8, 1, 64, 1, "uniform mode: tessellation level of every edge", "u_tess_level", {}},
        {"edge_pixels", "Edge length (px)", ParamType::Float, 12, 2, 64, 1, "adaptive mode: target edge length on screen",
         "u_tess_edge_pixels", {}},
        {"max_level", "Max level", ParamType::Float, 32, 1, 64, 1, "adaptive mode: the largest level used",
         "u_tess_max_level", {}},
    };
    i.maps = kNeedsHeight;
    i.mesh_form = MeshForm::Patches;
    return i;
}

std::unique_ptr<Technique> make_tess() {
    ShaderTechnique::Config c;
    c.info = tess_info();
    c.programs = {{"technique.tess", "techniques/common/patch.vert", "techniques/tess/tess.tesc", "techniques/tess/tess.tese", "",
                   "techniques/common/height_normal.frag", {}}};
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
