// SPDX-License-Identifier: MIT
#include "app/commands.h"
#include "core/huge_pages.h"
#include "renderer/gl_context.h"

#include <cstdio>

namespace relief::app {

CommandSpec info_command() {
    CommandSpec c;
    c.name = "info";
    c.summary = "print the GL driver, its limits, and whether its timer queries can be trusted";
    c.synopsis = "relief info [--window]";
    c.flags = {{"window", "", "query a GLFW window context instead of headless EGL"}};
    c.run = [](const ParsedArgs& args) {
        std::unique_ptr<renderer::GlContext> ctx;
        if (args.has("window")) ctx = renderer::create_window_context({});
        else ctx = renderer::create_headless_context({});
        const renderer::GlInfo i = renderer::query_gl_info();
        std::printf("context:             %s\n", ctx->backend_name().c_str());
        std::printf("GL vendor:           %s\n", i.vendor.c_str());
        std::printf("GL renderer:         %s\n", i.renderer.c_str());
        std::printf("GL version:          %s (%d.%d %s)\n", i.version.c_str(), i.major, i.minor, i.core_profile ? "core" : "compatibility");
        std::printf("GLSL version:        %s\n", i.glsl_version.c_str());
        std::printf("geometry shaders:    %s (max output vertices %d)\n", i.has_geometry_shaders ? "yes" : "no", i.max_geometry_output_vertices);
        std::printf("tessellation:        %s (max level %d, max patch vertices %d)\n", i.has_tessellation ? "yes" : "no",
                    i.max_tess_level, i.max_patch_vertices);
        std::printf("GPU timer queries:   %s (%d bits; %s)\n", i.timer_queries_trustworthy ? "trustworthy" : "NOT trustworthy",
                    i.timer_query_bits, i.timer_query_note.c_str());
        std::printf("huge-page malloc:    %s\n", huge_page_malloc_status().c_str());
        return 0;
    };
    return c;
}

}  // namespace relief::app
