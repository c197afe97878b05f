// SPDX-License-Identifier: MIT
#pragma once
// The parallax family shares one shader (shaders/techniques/parallax/parallax.frag, variant PARALLAX_METHOD)
// and its option parameters; each member is its own technique unit (parallax, steep, pom, relief).
#include "renderer/techniques/shader_technique.h"

namespace relief::renderer::parallax {

enum class Method { OffsetLimited = 0, Steep = 1, Occlusion = 2, Relief = 3 };

/// The options every member has: self-shadowing and silhouette clipping.
inline std::vector<ParamSpec> option_params() {
    return {
        {"shadows", "Self-shadowing", ParamType::Bool, 0, 0, 1, 1, "march from the hit towards the light", "", {}, "PARALLAX_SHADOWS"},
        {"shadow_steps", "Shadow steps", ParamType::Int, 16, 1, 64, 1, "samples of the shadow ray", "u_shadow_steps", {}},
        {"silhouette", "Silhouette clipping", ParamType::Bool, 0, 0, 1, 1,
         "curved meshes: discard rays that leave the relief without a hit (bends the search by the curvature)",
         "", {}, "PARALLAX_SILHOUETTE"},
    };
}

inline std::unique_ptr<Technique> make(TechniqueInfo info, Method method) {
    ShaderTechnique::Config c;
    c.info = std::move(info);
    c.programs = {{"technique." + c.info.id, kMeshVertexShader, "", "", "", "techniques/parallax/parallax.frag",
                   {"PARALLAX_METHOD " + std::to_string(int(method))}}};
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer::parallax
