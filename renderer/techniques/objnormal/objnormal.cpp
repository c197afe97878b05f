// SPDX-License-Identifier: MIT
// Object-space normal mapping.
#include "renderer/techniques/shader_technique.h"

namespace relief::renderer {

TechniqueInfo objnormal_info() {
    TechniqueInfo i;
    i.id = "objnormal";
    i.display_name = "Normal mapping (object space)";
    i.short_name = "Obj normal";
    i.explanation =
        "The map stores the object-space normal directly, one texel for each point of this mesh (no tiling), so "
        "the shader only decodes it and applies the normal matrix: no tangents at all. The price is that the map "
        "belongs to this one mesh in this one pose: it cannot be tiled, reused or deformed, and overlapping UVs "
        "(the cube's faces) break it. One texture read per pixel; flat geometry.";
    i.maps = kNeedsObjectNormal;
    return i;
}

std::unique_ptr<Technique> make_objnormal() {
    ShaderTechnique::Config c;
    c.info = objnormal_info();
    c.programs = {{.label = "technique.objnormal", .vertex = kMeshVertexShader, .fragment = "techniques/objnormal/objnormal.frag"}};
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer
