// SPDX-License-Identifier: MIT
#pragma once
// The parallax family shares one shader (shaders/techniques/parallax/parallax.frag, variant PARALLAX_METHOD)
// and its option parameters; each member is its own technique unit (parallax, steep, pom, relief).
#include "renderer/techniques/shader_technique.h"

#include <algorithm>

namespace relief::renderer::parallax {

enum class Method { OffsetLimited = 0, Steep = 1, Occlusion = 2, Relief = 3 };

/// The options every member has: self-shadowing and silhouette clipping.
inline std::vector<ParamSpec> option_params() {
    return {
        {.key = "shadows", .label = "Self-shadowing", .type = ParamType::Bool, .default_value = 0,
         .help = "march from the hit towards the light"},
        {.key = "shadow_steps", .label = "Shadow steps", .type = ParamType::Int, .default_value = 16, .min = 1, .max = 64,
         .step = 1, .help = "samples of the shadow ray"},
        {.key = "silhouette", .label = "Silhouette clipping", .type = ParamType::Bool, .default_value = 0,
         .help = "curved meshes: discard rays that leave the relief without a hit (bends the search by the curvature)"},
    };
}

/// Height (or cone-map) reads per pixel at worst, for the pane's fetch budget: the march at its step limit
/// (POM's max_steps at grazing views, plus its line intersection), the binary refinement, the shadow ray
/// when on, and the final read. Cone stepping uses it too.
inline double march_fetches_per_pixel(const ParamValues& v) {
    auto param = [&](const char* key) { return v.find(key) ? v.get(key) : 0.0; };
    const double march = v.find("max_steps") ? param("max_steps") + 1.0 : std::max(param("steps"), 1.0);
    const double shadow = v.find("shadows") && v.get_bool("shadows") ? param("shadow_steps") : 0.0;
    return 1.0 + march + param("refine_steps") + shadow;
}

/// A member's technique: `bindings` for its own parameters; the options' bindings are added for the options
/// its info declares.
inline std::unique_ptr<Technique> make(TechniqueInfo info, Method method, std::vector<ParamBinding> bindings = {}) {
    ShaderTechnique::Config c;
    c.info = std::move(info);
    c.programs = {{.label = "technique." + c.info.id, .vertex = kMeshVertexShader, .fragment = "techniques/parallax/parallax.frag",
                   .defines = {"PARALLAX_METHOD " + std::to_string(int(method))}}};
    const std::vector<ParamBinding> options = {{.key = "shadows", .define = "PARALLAX_SHADOWS"},
                                               {.key = "shadow_steps", .uniform = "u_shadow_steps"},
                                               {.key = "silhouette", .define = "PARALLAX_SILHOUETTE"}};
    for (const ParamBinding& b : options)
        if (c.info.find_param(b.key)) bindings.push_back(b);
    c.bindings = std::move(bindings);
    c.fetches_per_pixel = march_fetches_per_pixel;
    return std::make_unique<ShaderTechnique>(std::move(c));
}

}  // namespace relief::renderer::parallax
