// SPDX-License-Identifier: MIT
#include "renderer/pane_compose.h"

#include "core/error.h"
#include "renderer/text_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace relief::renderer {

const char* timing_source_name(TimingSource s) {
    return s == TimingSource::CpuGlFinish ? "cpu-glfinish" : "gpu-timer-query";
}

namespace {
std::string format(const char* fmt, double a) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, a);
    return buf;
}
std::string count_text(std::uint64_t n) {
    if (n >= 1000000) return format("%.2fM", double(n) / 1e6);
    if (n >= 1000) return format("%.1fk", double(n) / 1e3);
    return std::to_string(n);
}

void blit(maps::Image8& dst, const maps::Image8& src, int dx, int dy, int src_x0 = 0, int src_x1 = -1) {
    if (src_x1 < 0) src_x1 = src.width;
    for (int y = 0; y < src.height && dy + y < dst.height; ++y)
        for (int x = src_x0; x < src_x1 && dx + x < dst.width; ++x) {
            for (int c = 0; c < 3; ++c) dst.at(dx + x, dy + y, c) = src.at(x, y, c);
            dst.at(dx + x, dy + y, 3) = 255;
        }
}

void draw_label(maps::Image8& img, int x, int y, const std::vector<std::string>& lines, int scale) {
    int w = 0, h = 0;
    const int line_h = 10 * scale;
    for (const std::string& l : lines) w = std::max(w, measure_text(l, scale).first);
    h = int(lines.size()) * line_h;
    fill_rect(img, x, y, w + 8, h + 6, {0, 0, 0, 170});
    for (size_t i = 0; i < lines.size(); ++i)
        draw_text(img, x + 4, y + 4 + int(i) * line_h, lines[i],
                  i == 0 ? Rgba8{255, 230, 120, 255} : Rgba8{235, 235, 235, 255}, scale);
}
}  // namespace

std::vector<std::string> pane_label_lines(const Pane& p) {
    std::vector<std::string> lines;
    lines.push_back(p.label);
    lines.push_back((p.timings_hidden ? std::string("-- ms ") : format("%.2f ms ", p.frame_ms)) +
                    timing_source_name(p.timing_source));
    if (!p.invalid_reason.empty()) {
        lines.push_back("err n/a: invalid input");
        lines.push_back(p.invalid_reason);
    } else if (p.error.measured) {
        lines.push_back(format("err %.4f", p.error.mean_abs_linear) + format(" >%.1f%%", 100.0 * p.error.share_over) +
                        format(" sil %.1f%%", 100.0 * p.error.silhouette_mismatch));
        std::string kinds = format("shade %.4f", p.error.shading_error);
        if (p.error.uv_measured) kinds += format(" uv %.2f tx", p.error.uv_error_texels);
        lines.push_back(kinds);
    } else {
        lines.push_back("reference (ground truth)");
    }
    // The GPU's count where there is one (labelled as such), else the technique's estimate.
    const std::string cpu = p.timings_hidden ? std::string("  cpu -- ms") : format("  cpu %.2f ms", p.cpu_submit_ms);
    if (p.primitives_generated > 0) lines.push_back(count_text(p.primitives_generated) + " prims generated" + cpu);
    else lines.push_back(count_text(p.stats.triangles_drawn) + " tris (est.)" + cpu);
    return lines;
}

maps::Image8 compose_layout(PaneLayout layout, const std::vector<Pane>& panes, const maps::Image8* truth, int width,
                            int height, const ComposeOptions& options) {
    if (panes.empty()) throw Error("compose_layout: no panes");
    maps::Image8 out(width, height, 4, 0, maps::ColorSpace::Srgb);
    const std::uint8_t bg = std::uint8_t(std::lround(kBackgroundSrgb * 255.0f));
    for (size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = (i % 4 == 3) ? 255 : bg;
    auto image_of = [&](const Pane& p) {
        if (options.heat_map && truth) return error_heat_map(p.image, *truth);
        return p.image;
    };
    if (layout == PaneLayout::Wipe) {
        if (panes.size() != 2) throw Error("--layout wipe: needs exactly two techniques");
        const int divider = std::clamp(int(std::lround(options.wipe_position * width)), 0, width);
        blit(out, image_of(panes[0]), 0, 0, 0, divider);
        blit(out, image_of(panes[1]), 0, 0, divider, width);
        fill_rect(out, divider - 1, 0, 2, height, {255, 255, 255, 255});
        const int scale = width >= 800 ? 2 : 1;
        if (options.labels) {
            draw_label(out, 4, 4, pane_label_lines(panes[0]), scale);
            const std::vector<std::string> right = pane_label_lines(panes[1]);
            int w = 0;
            for (const std::string& l : right) w = std::max(w, measure_text(l, scale).first);
            draw_label(out, width - w - 12, 4, right, scale);
        }
        return out;
    }
    const LayoutGeometry g = layout_geometry(layout, int(panes.size()), width, height);
    const int scale = g.pane_width >= 400 ? 2 : 1;
    for (size_t i = 0; i < panes.size(); ++i) {
        const int px = int(i % size_t(g.columns)) * g.pane_width, py = int(i / size_t(g.columns)) * g.pane_height;
        maps::Image8 pane = image_of(panes[i]);
        if (options.labels) draw_label(pane, 3, 3, pane_label_lines(panes[i]), scale);  // clipped to the pane
        blit(out, pane, px, py);
        if (g.columns * g.rows > 1) {  // thin separators
            fill_rect(out, px, py, g.pane_width, 1, {90, 90, 90, 255});
            fill_rect(out, px, py, 1, g.pane_height, {90, 90, 90, 255});
        }
        if (layout == PaneLayout::Single) break;
    }
    return out;
}

}  // namespace relief::renderer
