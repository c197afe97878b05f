// SPDX-License-Identifier: MIT
#include "app/commands.h"
#include "core/error.h"
#include "maps/image_io.h"
#include "mesh/primitives.h"
#include "renderer/basic_scene.h"
#include "renderer/comparison.h"
#include "renderer/gl_context.h"
#include "renderer/shader_loader.h"
#include "renderer/techniques/registry.h"

#include <cstdio>

namespace relief::app {

namespace {

int render_techniques(const ParsedArgs& args) {
    const std::vector<std::string> ids = renderer::parse_technique_list(args.get("techniques"));
    const renderer::Layout layout = renderer::parse_layout(args.get("layout", "grid"));
    if (layout == renderer::Layout::Wipe && ids.size() != 2) throw UsageError("--layout wipe: needs exactly two techniques");
    if (layout == renderer::Layout::Single && ids.size() != 1) throw UsageError("--layout single: needs exactly one technique");
    std::map<std::string, renderer::ParamValues> values = renderer::default_param_values();
    renderer::apply_set_arguments(args.get_all("set"), values);
    const auto [w, h] = args.get_size("size", {1280, 720}, 16, 4096);
    const std::string mesh_name = args.get("mesh", "plane");

    auto ctx = renderer::create_headless_context({});
    const renderer::ShaderLibrary shaders{renderer::default_shader_root()};
    const renderer::TechniqueScene scene(mesh_name, values.at("scene"));
    renderer::TechniqueSet techniques(shaders, ids);
    const renderer::LayoutGeometry g = renderer::layout_geometry(layout, int(ids.size()), w, h);
    renderer::PaneRenderOptions opts;
    opts.width = g.pane_width;
    opts.height = g.pane_height;
    opts.warmup_frames = 1;  // shader compilation and mesh upload happen on the first draw: keep them out of the timing
    opts.error_threshold = args.get_double("threshold", 0.05, 0.0, 1.0);
    const renderer::PaneSet set = renderer::render_panes(techniques, scene, values, ids, opts);
    renderer::ComposeOptions compose;
    compose.labels = !args.has("no-labels");
    compose.heat_map = args.has("heat-map");
    compose.wipe_position = args.get_double("wipe", 0.5, 0.0, 1.0);
    const maps::Image8 img = renderer::compose_layout(layout, set.panes, &set.truth, w, h, compose);
    maps::save_png(args.get("out"), img);
    std::printf("wrote %s (%dx%d, mesh %s, %s)\n", args.get("out").c_str(), w, h, mesh_name.c_str(),
                values.at("scene").to_string().c_str());
    // err: image error (either covers), sil: silhouette mismatch, shade: shading error (both cover), uv: position
    // error in height-map texels; prims: GL_PRIMITIVES_GENERATED of the pane's draw.
    std::printf("%-8s %10s %-16s %10s %9s %8s %9s %9s %10s\n", "pane", "ms", "source", "err", ">thr", "sil", "shade",
                "uv(tx)", "prims");
    for (const renderer::Pane& p : set.panes) {
        if (!p.error.measured) {  // the truth itself, or a pane whose inputs are invalid for its method
            std::printf("%-8s %10.2f %-16s %10s %9s %8s %9s %9s %10llu  %s\n", p.technique_id.c_str(), p.frame_ms,
                        renderer::timing_source_name(p.timing_source), "n/a", "n/a", "n/a", "n/a", "n/a",
                        static_cast<unsigned long long>(p.primitives_generated),
                        p.invalid_reason.empty() ? "(reference)" : p.invalid_reason.c_str());
            continue;
        }
        std::printf("%-8s %10.2f %-16s %10.5f %8.2f%% %7.2f%% %9.5f %9.2f %10llu\n", p.technique_id.c_str(), p.frame_ms,
                    renderer::timing_source_name(p.timing_source), p.error.mean_abs_linear, 100.0 * p.error.share_over,
                    100.0 * p.error.silhouette_mismatch, p.error.shading_error, p.error.uv_error_texels,
                    static_cast<unsigned long long>(p.primitives_generated));
    }
    return 0;
}

}  // namespace

CommandSpec render_command() {
    CommandSpec c;
    c.name = "render";
    c.summary = "render a built-in scene or a technique comparison headless (EGL) to a PNG";
    c.synopsis = "relief render --out OUT.png [--scene NAME] [--shading NAME] [--size WxH]\n"
                 "       relief render --techniques a,b,... [--layout grid|wipe|single] [--mesh NAME] [--set id.key=value]... --out OUT.png";
    c.description =
        "Deterministic: fixed camera, light and size. Output is written atomically. With --techniques, each technique "
        "is drawn in its own pane from the same view, labelled with its frame time (and where the time came from), its "
        "error against the ground truth (mean abs linear RGB, share over the threshold, silhouette mismatch) and its "
        "triangle count. Parameters: `relief render --techniques X --set X.bogus=1` lists a technique's keys and ranges.";
    c.flags = {{"scene", "NAME", "plane, sphere, cube or torus (default sphere; without --techniques)"},
               {"shading", "NAME", "flat, blinn-phong or phong (default blinn-phong; without --techniques)"},
               {"techniques", "LIST", "comma-separated technique ids, or 'all'"},
               {"layout", "NAME", "grid (default), wipe (two techniques) or single (one)"},
               {"mesh", "NAME", "plane (default), sphere, cube, torus or mirrored-plane (with --techniques)"},
               {"set", "ID.KEY=VALUE", "technique or scene parameter, e.g. pom.max_steps=32, scene.height_bits=8", true},
               {"heat-map", "", "draw each pane's error against the ground truth as a heat map"},
               {"wipe", "F", "wipe divider position, 0..1 of the width (default 0.5)"},
               {"threshold", "T", "linear error counted as 'over' (default 0.05)"},
               {"no-labels", "", "leave the labels out"},
               {"size", "WxH", "image size, 16..4096 per side (default 256; 1280x720 with --techniques)"},
               {"out", "OUT.png", "where to write the image (required)"}};
    c.run = [](const ParsedArgs& args) {
        if (!args.has("out")) throw UsageError("--out is required");
        if (args.has("techniques")) return render_techniques(args);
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
