// SPDX-License-Identifier: MIT
#pragma once
// The viewer's own GL programs (debug views, lines, wireframe), listed here once so that
// app/program_catalog.cpp can hand them to the shader test without linking the viewer. Header-only on
// purpose: renderer/ must not depend on app/ at link time.
#include "renderer/shader_loader.h"

#include <vector>

namespace relief::viewer {

/// Debug-surface variants, in the order of DebugView after Off (settings.h).
inline std::vector<renderer::ProgramDesc> debug_surface_programs() {
    std::vector<renderer::ProgramDesc> out;
    for (const char* variant : {"UV_CHECKER", "WORLD_NORMAL", "TANGENT", "BITANGENT", "TBN_BASE", "HEIGHT_MAP", "NORMAL_MAP", "HEIGHT_COLOR"}) {
        out.push_back({.label = std::string("viewer.debug.") + variant,
                       .vertex = "scene/mesh.vert",
                       .fragment = "viewer/debug_surface.frag",
                       .defines = {std::string("DEBUG_") + variant}});
    }
    return out;
}
inline renderer::ProgramDesc debug_lines_program() {
    return {.label = "viewer.debug_lines",
            .vertex = "viewer/debug_lines.vert",
            .geometry = "viewer/debug_lines.geom",
            .fragment = "viewer/debug_lines.frag"};
}
inline renderer::ProgramDesc wireframe_program() {
    return {.label = "viewer.wireframe", .vertex = "scene/mesh.vert", .fragment = "viewer/solid.frag"};
}

inline std::vector<renderer::ProgramDesc> viewer_programs() {
    std::vector<renderer::ProgramDesc> all = debug_surface_programs();
    all.push_back(debug_lines_program());
    all.push_back(wireframe_program());
    return all;
}

}  // namespace relief::viewer
