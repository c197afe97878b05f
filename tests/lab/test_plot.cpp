// SPDX-License-Identifier: MIT
// renderer/plot.h: the sweep plots' drawing, from fixed data (no timing), against a golden image; and the
// properties a reader relies on: each series in its own colour where its values are, nothing where they are not.
#include "renderer/plot.h"
#include "tests/support/golden.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace relief;

namespace {

renderer::LinePlot sample_plot(bool log_y) {
    renderer::LinePlot p;
    p.title = log_y ? "cost (ms, log)" : "error vs truth";
    p.x_label = "camera elevation (deg)";
    p.y_label = log_y ? "ms" : "mean abs";
    for (int a = 0; a <= 85; a += 5) p.x.push_back(a);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    renderer::PlotSeries flat{"phong", {}}, pom{"pom", {}}, truth{"truth", {}};
    for (double a : p.x) {
        const double g = std::cos(a * 3.14159265 / 180.0);
        flat.y.push_back(log_y ? 1.0 : 0.04 + 0.01 * g);
        pom.y.push_back(log_y ? 4.0 + 3.0 * g : 0.01 + 0.03 * g * g * g);
        truth.y.push_back(log_y ? 60.0 : nan);  // the reference has no error of its own: no line
    }
    p.series = {flat, pom, truth};
    p.log_y = log_y;
    return p;
}

bool has_color(const maps::Image8& img, std::array<std::uint8_t, 4> c) {
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (img.at(x, y, 0) == c[0] && img.at(x, y, 1) == c[1] && img.at(x, y, 2) == c[2]) return true;
    return false;
}

}  // namespace

TEST(Plot, SweepSheetMatchesGolden) {
    const maps::Image8 img = renderer::plot_sheet("sweep test", {sample_plot(false), sample_plot(true)}, 2, 320, 200);
    EXPECT_EQ(img.width, 640);
    // Pixel-exact CPU drawing: any change is a change of the drawing code.
    EXPECT_TRUE(test::matches_golden("lab", "plot_sheet", img, {}));
}

TEST(Plot, SeriesWithoutValuesDrawNoLine) {
    renderer::LinePlot p = sample_plot(false);
    maps::Image8 img(320, 200, 4, 0, maps::ColorSpace::Srgb);
    renderer::draw_line_plot(img, 0, 0, 320, 200, p);
    EXPECT_TRUE(has_color(img, renderer::plot_color(0)));
    EXPECT_TRUE(has_color(img, renderer::plot_color(1)));
    EXPECT_FALSE(has_color(img, renderer::plot_color(2))) << "truth's values are all NaN";
    p.series[2].y[3] = 0.02;  // one value: a dot, no line
    renderer::draw_line_plot(img, 0, 0, 320, 200, p);
    EXPECT_TRUE(has_color(img, renderer::plot_color(2)));
}

TEST(Plot, HigherValuesAreDrawnHigher) {
    renderer::LinePlot p;
    p.x = {0, 1};
    p.series = {{"low", {1.0, 1.0}}, {"high", {3.0, 3.0}}};
    maps::Image8 img(200, 160, 4, 0, maps::ColorSpace::Srgb);
    renderer::draw_line_plot(img, 0, 0, 200, 160, p);
    const auto row_of = [&](size_t s) {
        for (int y = 0; y < img.height; ++y)
            for (int x = 60; x < img.width - 14; ++x)
                if (img.at(x, y, 0) == renderer::plot_color(s)[0] && img.at(x, y, 1) == renderer::plot_color(s)[1] &&
                    img.at(x, y, 2) == renderer::plot_color(s)[2])
                    return y;
        return -1;
    };
    ASSERT_GE(row_of(0), 0);
    ASSERT_GE(row_of(1), 0);
    EXPECT_LT(row_of(1), row_of(0)) << "image rows grow downwards";
}
