// SPDX-License-Identifier: MIT
// `relief bench`: each technique drawn full size for a warm-up plus N timed frames; JSON + CSV + a chart of
// cost (ratio to the Phong pane) against error (vs the ground truth).
#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "maps/image_io.h"
#include "renderer/comparison.h"
#include "renderer/gl_context.h"
#include "renderer/shader_loader.h"
#include "renderer/techniques/registry.h"
#include "renderer/text_overlay.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

namespace relief::app {

namespace {

std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return buf;
}

void write_text(const std::string& path, const std::string& text) {
    write_bytes_atomically(path, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

/// Cost (x, log scale, ratio to Phong) against error (y, mean abs linear), one labelled dot per technique.
maps::Image8 cost_error_chart(const std::vector<renderer::Pane>& panes, double phong_ms, const std::string& title) {
    const int w = 900, h = 560, left = 70, right = 30, top = 50, bottom = 60;
    maps::Image8 img(w, h, 4, 255, maps::ColorSpace::Srgb);
    for (size_t i = 0; i < img.pixels.size(); i += 4) img.pixels[i] = img.pixels[i + 1] = img.pixels[i + 2] = 28;
    double max_ratio = 2.0, max_err = 0.01;
    for (const renderer::Pane& p : panes) {
        max_ratio = std::max(max_ratio, p.frame_ms / phong_ms);
        if (p.error.measured) max_err = std::max(max_err, p.error.mean_abs_linear);
    }
    const double log_min = std::log10(0.5), log_max = std::log10(max_ratio * 1.5);
    const double err_max = max_err * 1.15;
    auto px = [&](double ratio) {
        const double t = (std::log10(std::max(ratio, 0.5)) - log_min) / (log_max - log_min);
        return left + int(std::lround(t * (w - left - right)));
    };
    auto py = [&](double err) { return h - bottom - int(std::lround(err / err_max * (h - top - bottom))); };
    const renderer::Rgba8 axis{150, 150, 150, 255}, grid{55, 55, 55, 255}, text{230, 230, 230, 255};
    for (double r : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0}) {
        if (r > max_ratio * 1.5) break;
        renderer::fill_rect(img, px(r), top, 1, h - top - bottom, grid);
        char buf[16];
        std::snprintf(buf, sizeof buf, "%gx", r);
        renderer::draw_text(img, px(r) - 8, h - bottom + 8, buf, text, 1);
    }
    for (int k = 0; k <= 4; ++k) {
        const double e = err_max * k / 4.0;
        renderer::fill_rect(img, left, py(e), w - left - right, 1, grid);
        char buf[16];
        std::snprintf(buf, sizeof buf, "%.3f", e);
        renderer::draw_text(img, 8, py(e) - 4, buf, text, 1);
    }
    renderer::fill_rect(img, left, top, 1, h - top - bottom, axis);
    renderer::fill_rect(img, left, h - bottom, w - left - right, 1, axis);
    renderer::draw_text(img, left, 14, title, {255, 230, 120, 255}, 2);
    renderer::draw_text(img, w / 2 - 150, h - 28, "frame cost, ratio to Phong (log scale)", text, 1);
    renderer::draw_text(img, 8, top - 16, "error vs truth (mean abs, linear RGB)", text, 1);
    struct Box {
        int x0, y0, x1, y1;
    };
    std::vector<Box> placed;  // label boxes so far: a label that would overlap one moves down a line
    for (const renderer::Pane& p : panes) {
        if (!p.error.measured && !p.invalid_reason.empty()) continue;  // no error to plot
        const int x = px(p.frame_ms / phong_ms), y = py(p.error.mean_abs_linear);
        const renderer::Rgba8 dot = p.error.measured ? renderer::Rgba8{255, 120, 60, 255} : renderer::Rgba8{90, 200, 255, 255};
        renderer::fill_rect(img, x - 3, y - 3, 7, 7, dot);
        const int tw = renderer::measure_text(p.technique_id, 1).first;
        Box b{x + 6, y - 10, x + 6 + tw, y};
        for (int tries = 0; tries < 8; ++tries) {
            const bool overlaps = std::any_of(placed.begin(), placed.end(), [&](const Box& o) {
                return b.x0 < o.x1 + 4 && o.x0 < b.x1 + 4 && b.y0 < o.y1 && o.y0 < b.y1;
            });
            if (!overlaps) break;
            b.y0 += 11, b.y1 += 11;
        }
        placed.push_back(b);
        if (b.y0 != y - 10) renderer::fill_rect(img, x + 1, y, 1, b.y0 - y + 8, {110, 110, 110, 255});  // leader line
        renderer::draw_text(img, b.x0, b.y0, p.technique_id, text, 1);
    }
    return img;
}

int run_bench(const ParsedArgs& args) {
    const std::vector<std::string> requested = renderer::parse_technique_list(args.get("techniques", "all"));
    std::vector<std::string> ids = requested;
    if (std::find(ids.begin(), ids.end(), "phong") == ids.end()) ids.insert(ids.begin(), "phong");  // the ratio's peer
    std::map<std::string, renderer::ParamValues> values = renderer::default_param_values();
    renderer::apply_set_arguments(args.get_all("set"), values);
    const auto [w, h] = args.get_size("size", {640, 360}, 16, 4096);
    const std::string mesh_name = args.get("mesh", "plane");
    const std::string out_dir = args.get("out-dir", "bench-out");
    std::filesystem::create_directories(out_dir);

    auto ctx = renderer::create_headless_context({});
    const renderer::GlInfo gl = renderer::query_gl_info();
    const renderer::ShaderLibrary shaders{renderer::default_shader_root()};
    const renderer::TechniqueScene scene(mesh_name, values.at("scene"));
    renderer::TechniqueSet techniques(shaders, ids);
    renderer::PaneRenderOptions opts;
    opts.width = w;
    opts.height = h;
    opts.warmup_frames = args.get_int("warmup", 3, 0, 1000);
    opts.timed_frames = args.get_int("frames", 20, 1, 10000);
    const auto t0 = std::chrono::steady_clock::now();
    const renderer::PaneSet set = renderer::render_panes(techniques, scene, values, ids, opts);
    const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double phong_ms = 1.0;
    for (const renderer::Pane& p : set.panes)
        if (p.technique_id == "phong") phong_ms = std::max(p.frame_ms, 1e-6);

    nlohmann::json j;
    j["date_utc"] = utc_now();
    j["command"] = "relief bench";
    j["gl"] = {{"renderer", gl.renderer}, {"version", gl.version}, {"vendor", gl.vendor},
               {"timer_queries_trustworthy", gl.timer_queries_trustworthy}, {"timer_query_note", gl.timer_query_note}};
    j["settings"] = {{"mesh", mesh_name}, {"width", w}, {"height", h}, {"warmup_frames", opts.warmup_frames},
                     {"timed_frames", opts.timed_frames}, {"scene", values.at("scene").to_string()},
                     {"error_threshold", opts.error_threshold}};
    j["peer"] = "phong";
    j["total_seconds"] = total_s;
    std::ostringstream csv;
    csv << "technique,median_ms,p95_ms,ratio_to_phong,cpu_submit_ms,timing_source,triangles_submitted,triangles_drawn,"
           "error_mean_abs_linear,error_share_over,silhouette_mismatch,shading_error,uv_error_texels,primitives_generated,"
           "invalid_reason,params,gl_renderer\n";
    for (const renderer::Pane& p : set.panes) {
        const double ratio = p.frame_ms / phong_ms;
        // Errors of the truth itself and of panes whose inputs are invalid are not applicable: null / "n/a".
        const auto metric = [&](double v) { return p.error.measured ? nlohmann::json(v) : nlohmann::json(nullptr); };
        j["techniques"].push_back({{"id", p.technique_id}, {"median_ms", p.frame_ms}, {"p95_ms", p.frame_p95_ms},
                                   {"ratio_to_phong", ratio}, {"cpu_submit_ms", p.cpu_submit_ms},
                                   {"timing_source", renderer::timing_source_name(p.timing_source)},
                                   {"triangles_submitted", p.stats.triangles_submitted},
                                   {"triangles_drawn", p.stats.triangles_drawn}, {"samples_ms", p.frame_samples_ms},
                                   {"error_measured", p.error.measured}, {"error_mean_abs_linear", metric(p.error.mean_abs_linear)},
                                   {"error_share_over", metric(p.error.share_over)},
                                   {"silhouette_mismatch", metric(p.error.silhouette_mismatch)},
                                   {"shading_error", metric(p.error.shading_error)},
                                   {"uv_error_texels", p.error.uv_measured ? metric(p.error.uv_error_texels) : nullptr},
                                   {"primitives_generated", p.primitives_generated},
                                   {"invalid_reason", p.invalid_reason}, {"params", p.params}});
        const auto cell = [&](double v) { return p.error.measured ? std::to_string(v) : std::string("n/a"); };
        csv << p.technique_id << ',' << p.frame_ms << ',' << p.frame_p95_ms << ',' << ratio << ',' << p.cpu_submit_ms << ','
            << renderer::timing_source_name(p.timing_source) << ',' << p.stats.triangles_submitted << ','
            << p.stats.triangles_drawn << ',' << cell(p.error.mean_abs_linear) << ',' << cell(p.error.share_over) << ','
            << cell(p.error.silhouette_mismatch) << ',' << cell(p.error.shading_error) << ','
            << (p.error.uv_measured ? cell(p.error.uv_error_texels) : std::string("n/a")) << ',' << p.primitives_generated
            << ",\"" << p.invalid_reason << "\",\"" << p.params << "\",\"" << gl.renderer << "\"\n";
    }
    write_text(out_dir + "/bench.json", j.dump(2) + "\n");
    write_text(out_dir + "/bench.csv", csv.str());
    maps::save_png(out_dir + "/bench_chart.png",
                   cost_error_chart(set.panes, phong_ms, "cost vs error, " + mesh_name + " " + std::to_string(w) + "x" +
                                                             std::to_string(h) + ", " + gl.renderer));

    std::printf("%s, %dx%d, mesh %s, %d warm-up + %d frames per technique\n", gl.renderer.c_str(), w, h, mesh_name.c_str(),
                opts.warmup_frames, opts.timed_frames);
    std::printf("%-10s %9s %9s %8s %-16s %9s %10s\n", "technique", "median", "p95", "x phong", "source", "err", "tris");
    for (const renderer::Pane& p : set.panes)
        std::printf("%-10s %9.2f %9.2f %8.2f %-16s %9s %10llu %s\n", p.technique_id.c_str(), p.frame_ms, p.frame_p95_ms,
                    p.frame_ms / phong_ms, renderer::timing_source_name(p.timing_source),
                    p.error.measured ? std::to_string(p.error.mean_abs_linear).c_str() : "n/a",
                    static_cast<unsigned long long>(p.stats.triangles_drawn), p.invalid_reason.c_str());
    std::printf("wrote %s/bench.json, bench.csv, bench_chart.png\n", out_dir.c_str());
    return 0;
}

}  // namespace

CommandSpec bench_command() {
    CommandSpec c;
    c.name = "bench";
    c.summary = "time every technique (warm-up + N frames) and write JSON, CSV and a cost-vs-error chart";
    c.synopsis = "relief bench [--techniques LIST] [--mesh NAME] [--size WxH] [--warmup N] [--frames N] [--set id.key=value]... [--out-dir DIR]";
    c.description =
        "A benchmark, not a test. Each technique is drawn full size into its own target: warm-up frames first, then "
        "timed frames (GPU timer queries where trustworthy, else glFinish + steady clock; the source is recorded). "
        "Errors are measured against the ground truth from the same view. Phong is always included: ratios are to it.";
    c.flags = {{"techniques", "LIST", "comma-separated technique ids or 'all' (default all)"},
               {"mesh", "NAME", "plane (default), sphere, cube, torus or mirrored-plane"},
               {"size", "WxH", "target size (default 640x360)"},
               {"warmup", "N", "untimed frames per technique (default 3)"},
               {"frames", "N", "timed frames per technique (default 20)"},
               {"set", "ID.KEY=VALUE", "technique or scene parameter", true},
               {"out-dir", "DIR", "where bench.json, bench.csv and bench_chart.png go (default bench-out)"}};
    c.run = run_bench;
    return c;
}

}  // namespace relief::app
