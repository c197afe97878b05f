// SPDX-License-Identifier: MIT
// The one pane-layout rule (renderer/pane_layout.h): `relief render` (layout_geometry, equal panes) and the
// viewer (place_panes, cells with gaps) pick the same grid for every pane count and area.
#include "core/error.h"
#include "renderer/pane_layout.h"

#include <gtest/gtest.h>

#include <set>

using namespace relief::renderer;

namespace {
int distinct_columns(const std::vector<PanePlacement>& cells) {
    std::set<int> xs;
    for (const PanePlacement& p : cells) xs.insert(p.render.x);
    return int(xs.size());
}
int distinct_rows(const std::vector<PanePlacement>& cells) {
    std::set<int> ys;
    for (const PanePlacement& p : cells) ys.insert(p.render.y);
    return int(ys.size());
}
}  // namespace

TEST(PaneLayout, RenderAndViewerPickTheSameGrid) {
    const PaneRect areas[] = {{0, 0, 1280, 720}, {370, 0, 910, 720}, {0, 0, 720, 1280}, {0, 0, 256, 192}};
    for (const PaneRect& area : areas)
        for (int n = 2; n <= 12; ++n) {
            const LayoutGeometry g = layout_geometry(PaneLayout::Grid, n, area.width, area.height);
            const std::vector<PanePlacement> cells = place_panes(PaneLayout::Grid, n, area, 0.5f);
            ASSERT_EQ(int(cells.size()), n);
            const int expected_rows = (n + g.columns - 1) / g.columns;
            EXPECT_EQ(distinct_columns(cells), std::min(n, g.columns))
                << n << " panes in " << area.width << "x" << area.height;
            EXPECT_EQ(distinct_rows(cells), expected_rows) << n << " panes in " << area.width << "x" << area.height;
            EXPECT_EQ(g.rows, expected_rows);
            for (const PanePlacement& p : cells) {
                EXPECT_GE(p.render.x, area.x);
                EXPECT_GE(p.render.y, area.y);
                EXPECT_LE(p.render.x + p.render.width, area.x + area.width);
                EXPECT_LE(p.render.y + p.render.height, area.y + area.height);
                // Equal panes in the CLI and gap-separated cells in the viewer differ by at most the gap.
                EXPECT_NEAR(p.render.width, g.pane_width, 3);
                EXPECT_NEAR(p.render.height, g.pane_height, 3);
            }
        }
}

TEST(PaneLayout, AWideAreaGetsAWideGrid) {
    // Eight panes in a 16:9 image: 4 x 2 (cells near 1.1:1), not the 3 x 3 with an empty cell that
    // ceil(sqrt(n)) columns gave the viewer before the rule was shared.
    const GridShape wide = grid_shape(8, 1280, 720);
    EXPECT_EQ(wide.columns, 4);
    EXPECT_EQ(wide.rows, 2);
    const GridShape tall = grid_shape(8, 720, 1280);
    EXPECT_EQ(tall.columns, 2);
    EXPECT_EQ(tall.rows, 4);
    EXPECT_EQ(distinct_columns(place_panes(PaneLayout::Grid, 8, {0, 0, 1280, 720}, 0.5f)), 4);
}

TEST(PaneLayout, NamesRoundTripAndUnknownNamesSayTheParameter) {
    for (PaneLayout l : {PaneLayout::Single, PaneLayout::Grid, PaneLayout::Wipe})
        EXPECT_EQ(parse_pane_layout(pane_layout_name(l)), l);
    try {
        parse_pane_layout("diagonal");
        FAIL() << "an unknown layout must throw";
    } catch (const relief::Error& e) {
        EXPECT_EQ(std::string(e.what()), "layout: unknown layout 'diagonal' (valid: single, grid, wipe)");
    }
}
