// SPDX-License-Identifier: MIT
// Geometry-shader displacement (seed 3.5.2).
#include "renderer/techniques/shader_technique.h"

namespace relief::renderer {

TechniqueInfo gs_info() {
    TechniqueInfo i;
    i.id = "gs";
    i.display_name = "Geometry-shader displacement (seed 3.5.2)";
    i.short_name = "GS displace";
    i.explanation =
        "The geometry shader splits each triangle into level^2 smaller ones and moves every new point along the "
        "interpolated normal by the height map, p' = p + n*s*(h-1), as the seed describes. Real geometry again, "
        "but the amount of subdivision is capped by the geometry shader's output limit (level 7 here) and is the "
        "same everywhere; geometry shaders amplifying this much are slow on most GPUs, which is why tessellation "
        "replaced them.";
    i.params = {{.key = "level", .label = "Subdivision level", .type = ParamType::Int, .default_value = 4, .min = 1, .max = 7,
                 .step = 1, .help = "each triangle becomes level^2 triangles"}};
    i.maps = kNeedsHeight;
    return i;
}

std::unique_ptr<Technique> make_gs() {
    ShaderTechnique::Config c;
    c.info = gs_info();
    c.programs = {{.label = "technique.gs", .vertex = "techniques/common/patch.vert", .geometry = "techniques/gs/subdivide.geom",
                   .fragment = "techniques/common/height_normal.frag"}};
    // Wireframe: the geometry stage itself numbers its triangles' corners (GS_WIRE, techniques/common/wire.glsl).
    c.wire_pass =
        ShaderTechnique::Config::WirePass{.fragment = "techniques/common/wire.frag", .defines = {"GS_WIRE 1"}};
    // One vertex per corner, with its triangle's seam edges (TechniqueSceneData::make_patch_mesh).
    c.make_mesh = [](const TechniqueSceneData& scene, const ParamValues&) { return scene.make_patch_mesh(); };
    c.bindings = {{.key = "level", .uniform = "u_gs_level"}};
    c.amplification = [](const ParamValues& v) { return double(v.get_int("level") * v.get_int("level")); };
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer
