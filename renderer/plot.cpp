// SPDX-License-Identifier: MIT
#include "renderer/plot.h"

#include "renderer/text_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace relief::renderer {

namespace {

constexpr Rgba8 kBackground{28, 28, 28, 255}, kFrame{150, 150, 150, 255}, kGrid{58, 58, 58, 255},
    kText{230, 230, 230, 255}, kTitle{255, 230, 120, 255};

std::string tick_text(double v) {
    char buf[32];
    const double a = std::abs(v);
    if (a != 0.0 && (a < 1e-3 || a >= 1e5)) std::snprintf(buf, sizeof buf, "%.0e", v);
    else std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

/// Round tick values covering [lo, hi]: steps of 1, 2 or 5 times a power of ten, about `count` of them.
std::vector<double> nice_ticks(double lo, double hi, int count) {
    const double raw = (hi - lo) / std::max(count, 1);
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    double step = p;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) {
            step = m * p;
            break;
        }
    std::vector<double> ticks;
    for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step)
        ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    return ticks;
}

/// A line two pixels wide (Bresenham, each step a 2x2 dot), clipped by fill_rect.
void draw_line(maps::Image8& img, int x0, int y0, int x1, int y1, Rgba8 c) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    for (int guard = 0; guard < 100000; ++guard) {
        fill_rect(img, x0, y0, 2, 2, c);
        if (x0 == x1 && y0 == y1) break;
        const int e2 = 2 * err;
        if (e2 >= dy) err += dy, x0 += sx;
        if (e2 <= dx) err += dx, y0 += sy;
    }
}

}  // namespace

Rgba8 plot_color(size_t i) {
    static const Rgba8 palette[12] = {{255, 120, 60, 255},  {90, 200, 255, 255},  {140, 230, 90, 255},
                                      {250, 210, 60, 255},  {220, 110, 230, 255}, {255, 255, 255, 255},
                                      {60, 160, 120, 255},  {255, 150, 170, 255}, {150, 150, 255, 255},
                                      {200, 170, 120, 255}, {120, 255, 220, 255}, {180, 60, 60, 255}};
    return palette[i % 12];
}

void draw_line_plot(maps::Image8& img, int x, int y, int width, int height, const LinePlot& plot) {
    fill_rect(img, x, y, width, height, kBackground);
    const int left = x + 56, right = x + width - 12, top = y + 26, bottom = y + height - 34;
    if (right - left < 20 || bottom - top < 20 || plot.x.empty()) return;
    draw_text(img, x + 6, y + 6, plot.title, kTitle, 1);

    // The value range over every finite value (positive ones on a log axis).
    double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
    for (const PlotSeries& s : plot.series)
        for (double v : s.y)
            if (std::isfinite(v) && (!plot.log_y || v > 0.0)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (lo > hi) lo = 0.0, hi = 1.0;  // nothing to draw: still an empty, labelled frame
    const auto ty = [&](double v) { return plot.log_y ? std::log10(v) : v; };
    double ylo = plot.log_y ? std::floor(ty(lo)) : std::min(0.0, lo), yhi = plot.log_y ? std::ceil(ty(hi)) : hi;
    if (yhi - ylo < 1e-12) yhi = ylo + (plot.log_y ? 1.0 : std::max(1e-3, std::abs(ylo)));
    if (!plot.log_y) yhi += (yhi - ylo) * 0.08;  // headroom above the highest line
    const double xlo = plot.x.front(), xhi = plot.x.back() > xlo ? plot.x.back() : xlo + 1.0;
    const auto px = [&](double v) { return left + int(std::lround((v - xlo) / (xhi - xlo) * (right - left))); };
    const auto py = [&](double v) { return bottom - int(std::lround((ty(v) - ylo) / (yhi - ylo) * (bottom - top))); };

    if (plot.log_y) {
        for (double e = ylo; e <= yhi + 1e-9; e += 1.0) {
            const double v = std::pow(10.0, e);
            fill_rect(img, left, py(v), right - left, 1, kGrid);
            draw_text(img, x + 4, py(v) - 4, tick_text(v), kText, 1);
        }
    } else {
        for (double v : nice_ticks(ylo, yhi, 4)) {
            if (v > yhi) continue;
            fill_rect(img, left, py(v), right - left, 1, kGrid);
            draw_text(img, x + 4, py(v) - 4, tick_text(v), kText, 1);
        }
    }
    for (double v : nice_ticks(xlo, xhi, 6)) {
        fill_rect(img, px(v), top, 1, bottom - top, kGrid);
        const std::string t = tick_text(v);
        draw_text(img, px(v) - measure_text(t, 1).first / 2, bottom + 5, t, kText, 1);
    }
    fill_rect(img, left, top, 1, bottom - top + 1, kFrame);
    fill_rect(img, left, bottom, right - left + 1, 1, kFrame);
    draw_text(img, left + (right - left - measure_text(plot.x_label, 1).first) / 2, bottom + 18, plot.x_label, kText,
              1);
    draw_text(img, x + width - 12 - measure_text(plot.y_label, 1).first, y + 6, plot.y_label, kText, 1);

    for (size_t s = 0; s < plot.series.size(); ++s) {
        const Rgba8 c = plot_color(s);
        const PlotSeries& series = plot.series[s];
        const std::vector<double>& v = series.y;
        const std::vector<double>& xs = series.x.empty() ? plot.x : series.x;
        const auto drawable = [&](size_t i) {
            return i < v.size() && std::isfinite(v[i]) && std::isfinite(xs[i]) && (!plot.log_y || v[i] > 0.0);
        };
        for (size_t i = 0; i < xs.size(); ++i) {
            if (!drawable(i)) continue;
            if (series.style == PlotStyle::Markers) {  // a square ring two pixels wide: what lies inside stays visible
                const int r = std::max(series.marker_radius, 2), x0 = px(xs[i]) - r, y0 = py(v[i]) - r,
                          side = 2 * r + 1;
                fill_rect(img, x0, y0, side, 2, c), fill_rect(img, x0, y0 + side - 2, side, 2, c);
                fill_rect(img, x0, y0, 2, side, c), fill_rect(img, x0 + side - 2, y0, 2, side, c);
                continue;
            }
            if (series.style == PlotStyle::LineAndDots) fill_rect(img, px(xs[i]) - 2, py(v[i]) - 2, 5, 5, c);
            if (i + 1 < xs.size() && drawable(i + 1))
                draw_line(img, px(xs[i]), py(v[i]), px(xs[i + 1]), py(v[i + 1]), c);
        }
    }
}

maps::Image8 plot_sheet(const std::string& title, const std::vector<LinePlot>& plots, int columns, int cell_width,
                        int cell_height) {
    columns = std::max(1, columns);
    const int rows = std::max(1, int((plots.size() + size_t(columns) - 1) / size_t(columns)));
    // The legend: one entry per series of the first plot, wrapped over as many lines as it needs.
    std::vector<std::string> names;
    if (!plots.empty())
        for (const PlotSeries& s : plots.front().series) names.push_back(s.name);
    const int width = columns * cell_width;
    std::vector<std::pair<int, int>> at;  // each legend entry's position below the title
    int lx = 8, ly = 0;
    for (const std::string& n : names) {
        const int w = 16 + measure_text(n, 1).first + 14;
        if (lx + w > width - 8 && lx > 8) lx = 8, ly += 14;
        at.emplace_back(lx, ly);
        lx += w;
    }
    const int header = 30 + (names.empty() ? 0 : ly + 18);
    maps::Image8 img(width, header + rows * cell_height, 4, 255, maps::ColorSpace::Srgb);
    fill_rect(img, 0, 0, img.width, img.height, {18, 18, 18, 255});
    draw_text(img, 8, 8, title, kTitle, 2);
    for (size_t i = 0; i < names.size(); ++i) {
        fill_rect(img, at[i].first, 32 + at[i].second + 2, 12, 4, plot_color(i));
        draw_text(img, at[i].first + 16, 32 + at[i].second, names[i], kText, 1);
    }
    for (size_t i = 0; i < plots.size(); ++i) {
        const int c = int(i) % columns, r = int(i) / columns;
        draw_line_plot(img, c * cell_width + 2, header + r * cell_height + 2, cell_width - 4, cell_height - 4,
                       plots[i]);
    }
    return img;
}

}  // namespace relief::renderer
