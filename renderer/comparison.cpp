// SPDX-License-Identifier: MIT
#include "renderer/comparison.h"

#include "core/error.h"
#include "mesh/uv_coverage.h"
#include "renderer/basic_scene.h"
#include "renderer/gl_context.h"
#include "renderer/techniques/registry.h"
#include "renderer/text_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace relief::renderer {

// ---------------------------------------------------------------------------------------------------------
// TechniqueSet

TechniqueSet::TechniqueSet(const ShaderLibrary& shaders, const std::vector<std::string>& ids) {
    std::vector<std::string> all = ids;
    for (const TechniqueInfo& info : all_technique_infos())
        if (info.is_ground_truth) {
            truth_id_ = info.id;
            if (std::find(all.begin(), all.end(), info.id) == all.end()) all.push_back(info.id);
        }
    for (const std::string& id : all) {
        if (techniques_.count(id)) continue;
        std::unique_ptr<Technique> t = make_technique(id);
        t->build(shaders);
        techniques_.emplace(id, std::move(t));
    }
}

Technique& TechniqueSet::get(const std::string& id) {
    auto it = techniques_.find(id);
    if (it == techniques_.end()) throw Error("technique '" + id + "' is not in this set");
    return *it->second;
}

// ---------------------------------------------------------------------------------------------------------
// Timing

const char* timing_source_name(TimingSource s) {
    return s == TimingSource::CpuGlFinish ? "cpu-glfinish" : "gpu-timer-query";
}

GpuTimerRing::GpuTimerRing(int size) : pending_(size_t(size), false) {
    for (int i = 0; i < size; ++i) queries_.push_back(gl::create_query(GL_TIME_ELAPSED));
}

void GpuTimerRing::begin() {
    if (pending_[size_t(next_)]) {  // ring full: the oldest must be collected first (rare; costs a wait)
        std::vector<double> dropped;
        drain(dropped);
    }
    glBeginQuery(GL_TIME_ELAPSED, queries_[size_t(next_)].id());
}

void GpuTimerRing::end() {
    glEndQuery(GL_TIME_ELAPSED);
    pending_[size_t(next_)] = true;
    next_ = (next_ + 1) % int(queries_.size());
}

void GpuTimerRing::poll(std::vector<double>& out) {
    for (size_t k = 0; k < queries_.size(); ++k) {
        const size_t i = (size_t(next_) + k) % queries_.size();  // oldest first
        if (!pending_[i]) continue;
        GLint available = 0;
        glGetQueryObjectiv(queries_[i].id(), GL_QUERY_RESULT_AVAILABLE, &available);
        if (!available) break;
        GLuint64 ns = 0;
        glGetQueryObjectui64v(queries_[i].id(), GL_QUERY_RESULT, &ns);
        out.push_back(double(ns) * 1e-6);
        pending_[i] = false;
    }
}

void GpuTimerRing::drain(std::vector<double>& out) {
    for (size_t k = 0; k < queries_.size(); ++k) {
        const size_t i = (size_t(next_) + k) % queries_.size();
        if (!pending_[i]) continue;
        GLuint64 ns = 0;
        glGetQueryObjectui64v(queries_[i].id(), GL_QUERY_RESULT, &ns);  // waits
        out.push_back(double(ns) * 1e-6);
        pending_[i] = false;
    }
}

PaneTimer::PaneTimer(bool trustworthy)
    : source_(trustworthy ? TimingSource::GpuTimerQuery : TimingSource::CpuGlFinish) {
    if (trustworthy) ring_ = std::make_unique<GpuTimerRing>(4);
}

void PaneTimer::begin() {
    if (source_ == TimingSource::CpuGlFinish) glFinish();
    else ring_->begin();
    start_ = std::chrono::steady_clock::now();
}

void PaneTimer::end() {
    const auto submitted = std::chrono::steady_clock::now();
    cpu_ms_.push_back(std::chrono::duration<double, std::milli>(submitted - start_).count());
    if (source_ == TimingSource::CpuGlFinish) {
        glFinish();
        frame_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count());
    } else {
        ring_->end();
        ring_->poll(frame_ms_);
    }
}

std::vector<double> PaneTimer::frame_times(bool wait) {
    if (ring_) {
        if (wait) ring_->drain(frame_ms_);
        else ring_->poll(frame_ms_);
    }
    return frame_ms_;
}

namespace {
double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const double pos = p * double(v.size() - 1);
    const size_t lo = size_t(std::floor(pos)), hi = std::min(v.size() - 1, lo + 1);
    return v[lo] + (v[hi] - v[lo]) * (pos - double(lo));
}

float srgb_code_to_linear(std::uint8_t c) { return maps::srgb_to_linear(float(c) / 255.0f); }
}  // namespace

// ---------------------------------------------------------------------------------------------------------
// Error

PaneError measure_error(const maps::Image8& pane, const maps::Image8& truth, double threshold) {
    if (pane.width != truth.width || pane.height != truth.height || pane.channels != 4 || truth.channels != 4)
        throw Error("measure_error: panes must be RGBA8 of the same size");
    float lut[256];
    for (int i = 0; i < 256; ++i) lut[i] = srgb_code_to_linear(std::uint8_t(i));
    PaneError e;
    e.measured = true;
    size_t over = 0, mismatch = 0;
    double sum = 0, sum_both = 0;
    for (int y = 0; y < pane.height; ++y) {
        for (int x = 0; x < pane.width; ++x) {
            const bool a = pane.at(x, y, 3) > 0, b = truth.at(x, y, 3) > 0;
            if (!a && !b) continue;
            ++e.pixels_compared;
            if (a != b) ++mismatch;
            double worst = 0, total = 0;
            for (int c = 0; c < 3; ++c) {
                const double d = std::abs(double(lut[pane.at(x, y, c)]) - double(lut[truth.at(x, y, c)]));
                total += d;
                worst = std::max(worst, d);
            }
            sum += total / 3.0;
            if (a && b) sum_both += total / 3.0, ++e.pixels_both;
            if (worst > threshold) ++over;
        }
    }
    if (e.pixels_compared) {
        const double n = double(e.pixels_compared);
        e.mean_abs_linear = sum / n;
        e.share_over = double(over) / n;
        e.silhouette_mismatch = double(mismatch) / n;
    }
    if (e.pixels_both) e.shading_error = sum_both / double(e.pixels_both);
    return e;
}

void measure_uv_error(PaneError& e, const maps::Image8& pane, const maps::Image8& truth, const maps::ImageF& pane_uv,
                      const maps::ImageF& truth_uv, glm::vec2 texels_per_uv) {
    if (pane_uv.empty() || truth_uv.empty() || pane_uv.width != pane.width || truth_uv.width != truth.width ||
        pane_uv.height != pane.height || truth_uv.height != truth.height || pane.width != truth.width || pane.height != truth.height)
        return;
    double sum = 0;
    size_t n = 0;
    for (int y = 0; y < pane.height; ++y)
        for (int x = 0; x < pane.width; ++x) {
            if (pane.at(x, y, 3) == 0 || truth.at(x, y, 3) == 0) continue;
            glm::vec2 d(pane_uv.at(x, y, 0) - truth_uv.at(x, y, 0), pane_uv.at(x, y, 1) - truth_uv.at(x, y, 1));
            d -= glm::round(d);  // the maps repeat every uv unit
            sum += double(glm::length(d * texels_per_uv));
            ++n;
        }
    e.uv_measured = true;
    e.uv_error_texels = n ? sum / double(n) : 0.0;
}

maps::Image8 error_heat_map(const maps::Image8& pane, const maps::Image8& truth, double full_scale) {
    maps::Image8 out(pane.width, pane.height, 4, 0, maps::ColorSpace::Srgb);
    const std::uint8_t bg = std::uint8_t(std::lround(kBackgroundSrgb * 255.0f));
    for (int y = 0; y < pane.height; ++y) {
        for (int x = 0; x < pane.width; ++x) {
            const bool a = pane.at(x, y, 3) > 0, b = truth.at(x, y, 3) > 0;
            if (!a && !b) {
                for (int c = 0; c < 3; ++c) out.at(x, y, c) = bg;
                continue;
            }
            double worst = 0;
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(double(srgb_code_to_linear(pane.at(x, y, c))) -
                                                 double(srgb_code_to_linear(truth.at(x, y, c)))));
            const double t = std::clamp(worst / full_scale, 0.0, 1.0) * 3.0;  // black -> red -> yellow -> white
            out.at(x, y, 0) = std::uint8_t(std::lround(255.0 * std::clamp(t, 0.0, 1.0)));
            out.at(x, y, 1) = std::uint8_t(std::lround(255.0 * std::clamp(t - 1.0, 0.0, 1.0)));
            out.at(x, y, 2) = std::uint8_t(std::lround(255.0 * std::clamp(t - 2.0, 0.0, 1.0)));
            out.at(x, y, 3) = 255;
        }
    }
    return out;
}

// ---------------------------------------------------------------------------------------------------------
// Panes

std::optional<std::string> pane_input_problem(const TechniqueInfo& info, const TechniqueSceneData& scene) {
    if (info.maps & kNeedsObjectNormal) {
        if (auto problem = mesh::object_space_uv_problem(scene.cpu_mesh, scene.mesh_info.uv_tiles))
            return "object space needs unique UVs: " + *problem;
    }
    return std::nullopt;
}

DrawStats draw_pane(Technique& technique, const TechniqueScene& scene, const ParamValues& values, int width, int height,
                    std::uint64_t* primitives_generated) {
    glClearColor(kBackgroundSrgb, kBackgroundSrgb, kBackgroundSrgb, 0.0f);  // alpha 0 = not covered
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!primitives_generated) return technique.draw(DrawInputs{scene, values, width, height});
    const gl::Query query = gl::create_query(GL_PRIMITIVES_GENERATED);
    glBeginQuery(GL_PRIMITIVES_GENERATED, query.id());
    const DrawStats stats = technique.draw(DrawInputs{scene, values, width, height});
    glEndQuery(GL_PRIMITIVES_GENERATED);
    GLuint64 count = 0;
    glGetQueryObjectui64v(query.id(), GL_QUERY_RESULT, &count);
    *primitives_generated = count;
    return stats;
}

PaneSet render_panes(TechniqueSet& techniques, const TechniqueScene& scene,
                               const std::map<std::string, ParamValues>& values, const std::vector<std::string>& ids,
                               const PaneRenderOptions& options) {
    std::vector<PaneJob> jobs;
    for (const std::string& id : ids) {
        Technique& t = techniques.get(id);
        jobs.push_back({&t, &scene, values.at(id), t.info().short_name});
    }
    PaneJob truth;
    if (const std::string& truth_id = techniques.truth_id(); !truth_id.empty())
        truth = {&techniques.get(truth_id), &scene, values.at(truth_id), ""};
    return render_pane_jobs(jobs, truth, options);
}

PaneSet render_pane_jobs(const std::vector<PaneJob>& jobs, const PaneJob& truth, const PaneRenderOptions& options) {
    const bool trustworthy = query_gl_info().timer_queries_trustworthy;
    RenderTarget target(options.width, options.height, "comparison.pane", true);
    // Round-robin: frame f of every technique before frame f + 1 of any, so a load spike on a shared machine
    // lands on all techniques alike instead of on whichever was being timed (ratios stay comparable).
    const size_t n = jobs.size();
    std::vector<Pane> panes(n);
    std::vector<PaneTimer> timers;
    const auto draw = [&](const PaneJob& j, std::uint64_t* primitives_generated = nullptr) {
        return draw_pane(*j.technique, *j.scene, j.values, options.width, options.height, primitives_generated);
    };
    const auto is_truth = [&](const PaneJob& j) {
        return truth.technique && j.technique == truth.technique && j.scene == truth.scene && j.values.to_string() == truth.values.to_string();
    };
    for (size_t i = 0; i < n; ++i) {
        panes[i].technique_id = jobs[i].technique->info().id;
        panes[i].label = jobs[i].label;
        panes[i].params = jobs[i].values.to_string();
        panes[i].invalid_reason = pane_input_problem(jobs[i].technique->info(), jobs[i].scene->data()).value_or("");
        timers.emplace_back(trustworthy);
    }
    target.bind();
    for (int f = 0; f < options.warmup_frames; ++f)
        for (size_t i = 0; i < n; ++i) draw(jobs[i]);
    for (int f = 0; f < std::max(1, options.timed_frames); ++f)
        for (size_t i = 0; i < n; ++i) {
            timers[i].begin();
            panes[i].stats = draw(jobs[i]);
            timers[i].end();
        }
    PaneSet set;
    std::vector<bool> truth_pane(n, false);
    for (size_t i = 0; i < n; ++i) {
        Pane& pane = panes[i];
        pane.timing_source = timers[i].source();
        pane.frame_samples_ms = timers[i].frame_times(true);
        pane.frame_ms = percentile(pane.frame_samples_ms, 0.5);
        pane.frame_p95_ms = percentile(pane.frame_samples_ms, 0.95);
        pane.cpu_submit_ms = percentile(timers[i].cpu_times(), 0.5);
        draw(jobs[i], &pane.primitives_generated);  // untimed, for the image and the GPU's own primitive count
        pane.image = target.read_rgba8();
        pane.surface_uv = target.read_surface_uv();
        target.bind();
        truth_pane[i] = is_truth(jobs[i]);
        if (truth_pane[i] && set.truth.empty()) set.truth = pane.image, set.truth_uv = pane.surface_uv;
        set.panes.push_back(std::move(pane));
    }
    if (set.truth.empty() && truth.technique) {
        draw(truth);
        set.truth = target.read_rgba8();
        set.truth_uv = target.read_surface_uv();
    }
    if (!set.truth.empty())
        for (size_t i = 0; i < n; ++i) {
            Pane& p = set.panes[i];
            if (truth_pane[i] || !p.invalid_reason.empty()) continue;
            const maps::ImageF& heights = jobs[i].scene->heights();
            p.error = measure_error(p.image, set.truth, options.error_threshold);
            measure_uv_error(p.error, p.image, set.truth, p.surface_uv, set.truth_uv,
                             glm::vec2(float(heights.width), float(heights.height)));
        }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return set;
}

// ---------------------------------------------------------------------------------------------------------
// Layouts

Layout parse_layout(const std::string& name) {
    if (name == "grid") return Layout::Grid;
    if (name == "wipe") return Layout::Wipe;
    if (name == "single") return Layout::Single;
    throw Error("--layout: unknown layout '" + name + "' (valid: grid, wipe, single)");
}

LayoutGeometry layout_geometry(Layout layout, int count, int width, int height) {
    LayoutGeometry g;
    if (layout != Layout::Grid || count <= 1) {
        g.pane_width = width, g.pane_height = height;
        return g;
    }
    double best = 1e9;
    for (int c = 1; c <= count; ++c) {
        const int r = (count + c - 1) / c;
        const double aspect = (double(width) / c) / (double(height) / r);
        const double score = std::abs(std::log(aspect / 1.1)) + 0.35 * double(c * r - count);
        if (score < best) best = score, g.columns = c, g.rows = r;
    }
    g.pane_width = width / g.columns;
    g.pane_height = height / g.rows;
    return g;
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
        draw_text(img, x + 4, y + 4 + int(i) * line_h, lines[i], i == 0 ? Rgba8{255, 230, 120, 255} : Rgba8{235, 235, 235, 255}, scale);
}
}  // namespace

std::vector<std::string> pane_label_lines(const Pane& p) {
    std::vector<std::string> lines;
    lines.push_back(p.label);
    lines.push_back((p.timings_hidden ? std::string("-- ms ") : format("%.2f ms ", p.frame_ms)) + timing_source_name(p.timing_source));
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
    if (p.primitives_generated > 0)
        lines.push_back(count_text(p.primitives_generated) + " prims generated" + cpu);
    else
        lines.push_back(count_text(p.stats.triangles_drawn) + " tris (est.)" + cpu);
    return lines;
}

maps::Image8 compose_layout(Layout layout, const std::vector<Pane>& panes, const maps::Image8* truth, int width,
                            int height, const ComposeOptions& options) {
    if (panes.empty()) throw Error("compose_layout: no panes");
    maps::Image8 out(width, height, 4, 0, maps::ColorSpace::Srgb);
    const std::uint8_t bg = std::uint8_t(std::lround(kBackgroundSrgb * 255.0f));
    for (size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = (i % 4 == 3) ? 255 : bg;
    auto image_of = [&](const Pane& p) {
        if (options.heat_map && truth) return error_heat_map(p.image, *truth);
        return p.image;
    };
    if (layout == Layout::Wipe) {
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
        if (layout == Layout::Single) break;
    }
    return out;
}

}  // namespace relief::renderer
