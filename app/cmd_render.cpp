// SPDX-License-Identifier: MIT
#include "app/commands.h"
#include "core/error.h"
#include "maps/image_io.h"
#include "mesh/primitives.h"
#include "renderer/basic_scene.h"
#include "renderer/gl_context.h"

#include <cstdio>

namespace relief::app {

CommandSpec render_command() {
    CommandSpec c;
    c.name = "render";
    c.summary = "render a built-in scene headless (EGL) to a PNG";
    c.synopsis = "relief render --out OUT.png [--scene NAME] [--shading NAME] [--size WxH]";
    c.description = "Deterministic: fixed camera, light and size. Output is written atomically.";
    c.flags = {{"scene", "NAME", "plane, sphere, cube or torus (default sphere)"},
               {"shading", "NAME", "flat, blinn-phong or phong (default blinn-phong)"},
               {"size", "WxH", "image size, 16..4096 per side (default 256)"},
               {"out", "OUT.png", "where to write the image (required)"}};
    c.run = [](const ParsedArgs& args) {
        if (!args.has("out")) throw UsageError("--out is required");
        const std::string scene = args.get("scene", "sphere");
        const renderer::BasicShading shading = renderer::parse_basic_shading(args.get("shading", "blinn-phong"));
        const auto [w, h] = args.get_size("size", {256, 256}, 16, 4096);
        const mesh::Mesh mesh = mesh::make_builtin(scene);
        auto ctx = renderer::create_headless_context({});
        const renderer::ShaderLibrary shaders{renderer::default_shader_root()};
        const maps::Image8 img = renderer::render_basic_scene(shaders, mesh, renderer::builtin_view(scene), shading, w, h);
        maps::save_png(args.get("out"), img);
        std::printf("wrote %s (%dx%d, %s, %s)\n", args.get("out").c_str(), w, h, scene.c_str(), args.get("shading", "blinn-phong").c_str());
        return 0;
    };
    return c;
}

}  // namespace relief::app
