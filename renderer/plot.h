// SPDX-License-Identifier: MIT
#pragma once
// Line plots drawn on the CPU into an RGBA8 image (GL-free): the angle sweeps of `relief bench --sweep`, one
// line per pane, labelled axes and a legend. Text is text_overlay.h's segment font.
#include "maps/image.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace relief::renderer {

/// How a series is drawn: a line with a dot at each value (the sweeps), a line alone (a dense profile), or
/// markers alone (samples).
enum class PlotStyle { LineAndDots, Line, Markers };

struct PlotSeries {
    std::string name;
    std::vector<double> y;  ///< one per x; NaN: no value there (not applicable), the line breaks
    /// Its own x values, one per y (within the plot's x range); empty: the plot's x.
    std::vector<double> x{};
    PlotStyle style = PlotStyle::LineAndDots;
    int marker_radius = 3;  ///< Markers: the ring's half size in pixels (a larger ring shows around a smaller one)
};

struct LinePlot {
    std::string title;
    std::string x_label, y_label;
    std::vector<double> x;  ///< increasing
    std::vector<PlotSeries> series;
    bool log_y = false;  ///< for costs spanning orders of magnitude (values <= 0 are not drawn)
};

/// The colour of series i (12 distinct ones, then repeating), shared by every plot and the legend.
std::array<std::uint8_t, 4> plot_color(size_t i);

/// Draws `plot` into the rectangle (x, y, width, height) of `image`: a dark frame, grid lines with tick
/// labels (y ticks at round values), the axis labels, the title, and each series as a line with dots.
void draw_line_plot(maps::Image8& image, int x, int y, int width, int height, const LinePlot& plot);

/// Several plots in a grid of `columns` with one title and one legend (the first plot's series names) on top.
maps::Image8 plot_sheet(const std::string& title, const std::vector<LinePlot>& plots, int columns, int cell_width,
                        int cell_height);

}  // namespace relief::renderer
