// SPDX-License-Identifier: MIT
#include "renderer/fetch_view.h"

#include "core/error.h"
#include "renderer/comparison.h"
#include "renderer/parallax_march.h"
#include "renderer/render_target.h"
#include "renderer/techniques/registry.h"
#include "renderer/techniques/shader_technique.h"
#include "renderer/text_overlay.h"
#include "shaders/techniques/common/fetch_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace relief::renderer {

std::unique_ptr<Technique> make_fetch_view_technique(const std::string& id) {
    if (!is_parallax_technique(id))
        throw Error(id + ": no fetch-count view (only the parallax family counts its reads)");
    std::unique_ptr<Technique> t = make_technique(id);
    const auto* shader = dynamic_cast<const ShaderTechnique*>(t.get());
    if (!shader) throw Error(id + ": not drawn by one shader, no fetch-count view");
    return shader->with_define("PARALLAX_FETCH_VIEW 1", ".fetches");
}

std::vector<ProgramDesc> fetch_view_programs() {
    std::vector<ProgramDesc> all;
    for (const std::string& id : parallax_technique_ids()) {
        const std::vector<ProgramDesc> p = make_fetch_view_technique(id)->programs();
        all.insert(all.end(), p.begin(), p.end());
    }
    return all;
}

FetchView render_fetch_view(Technique& fetch_technique, const TechniqueScene& scene, const ParamValues& values,
                            int width, int height) {
    RenderTarget target(width, height, "fetch_view", true);
    target.bind();
    draw_pane(fetch_technique, scene, values, width, height);
    FetchView v;
    v.image = target.read_rgba8();
    const maps::ImageF uv = target.read_surface_uv();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    v.counts = maps::ImageF(width, height, 1, -1.0f);
    double sum = 0.0;
    int covered = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (v.image.at(x, y, 3) == 0) continue;
            const float n = uv.at(x, y, 0);  // the fetch view writes its count where the uv would go
            v.counts.at(x, y) = n;
            v.max = std::max(v.max, int(std::lround(n)));
            sum += n;
            ++covered;
        }
    v.mean = covered ? sum / covered : 0.0;
    return v;
}

std::pair<int, int> draw_fetch_legend(maps::Image8& img, int right, int bottom, const FetchView& view, int scale) {
    const std::string title = "height + cone reads per pixel";
    char stats[96];
    std::snprintf(stats, sizeof stats, "mean %.1f, max %d", view.mean, view.max);
    const int bar_w = std::max(measure_text(title, scale).first, 96 * scale), bar_h = 8 * scale, line_h = 10 * scale;
    const int pad = 4, w = bar_w + 2 * pad, h = bar_h + 3 * line_h + 2 * pad + 2 * scale;
    const int x0 = right - w, y0 = bottom - h;
    const Rgba8 text{235, 235, 235, 255};
    fill_rect(img, x0, y0, w, h, {0, 0, 0, 200});
    draw_text(img, x0 + pad, y0 + pad, title, text, scale);
    const int bar_y = y0 + pad + line_h;
    for (int x = 0; x < bar_w; ++x) {
        const glm::vec3 c =
            shader::fetch_ramp_srgb(float(RELIEF_FETCH_FULL_SCALE) * float(x) / float(std::max(bar_w - 1, 1)));
        fill_rect(img, x0 + pad + x, bar_y, 1, bar_h,
                  {std::uint8_t(std::lround(c.r * 255.0f)), std::uint8_t(std::lround(c.g * 255.0f)),
                   std::uint8_t(std::lround(c.b * 255.0f)), 255});
    }
    for (int tick = 0; tick <= 4; ++tick) {  // the last is "or more": the ramp saturates
        const int n = RELIEF_FETCH_FULL_SCALE * tick / 4;
        const std::string label = std::to_string(n) + (tick == 4 ? "+" : "");
        const int tx = x0 + pad + int(std::lround(double(tick) / 4.0 * double(bar_w - 1)));
        fill_rect(img, tx, bar_y + bar_h, 1, 2 * scale, text);
        const int text_w = measure_text(label, scale).first;
        draw_text(img, std::clamp(tx - text_w / 2, x0 + pad, x0 + pad + bar_w - text_w), bar_y + bar_h + 3 * scale,
                  label, text, scale);
    }
    draw_text(img, x0 + pad, bar_y + bar_h + 3 * scale + line_h, stats, text, scale);
    return {w, h};
}

}  // namespace relief::renderer
