// SPDX-License-Identifier: MIT
// `relief view` as a person runs it: a real GLFW window under X (scripts/test.sh starts a private Xvfb and
// exports DISPLAY), a few frames, --screenshot, a golden compare, exit 0; and the command-line failures.
#include "maps/image_io.h"
#include "tests/support/golden.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace relief;
namespace fs = std::filesystem;

namespace {

// The window's default framebuffer under Xvfb renders exactly like the headless FBO on llvmpipe; the slack
// is for other rasterisers, as in the other goldens.
constexpr test::GoldenTolerance kWindowTolerance{.pixel_threshold = 3, .max_share = 0.5, .max_mean = 0.25};

bool have_display() {
    const char* d = std::getenv("DISPLAY");
    return d && *d;
}

#define REQUIRE_DISPLAY()                                                                                          \
    if (!have_display()) {                                                                                         \
        FAIL() << "no DISPLAY: viewer tests need an X server. Run them through scripts/test.sh (it starts Xvfb), " \
                  "or start `Xvfb :99 -screen 0 1280x720x24 &` and export DISPLAY=:99";                            \
    }

std::string view_command(const std::string& settings, const std::string& extra) {
    return test::relief_binary() + " view --deterministic --settings " + settings + " " + extra;
}

}  // namespace

TEST(ViewerWindow, ScreenshotOfTheRealWindowMatchesGolden) {
    REQUIRE_DISPLAY();
    const std::string dir = test::output_dir("viewer");
    const std::string settings = dir + "/window_settings.json", shot = dir + "/window_shot.png";
    fs::remove(settings);
    fs::remove(shot);
    const test::CommandResult r = test::run_command(
        view_command(settings, "--size 800x450 --frames 3 --screenshot " + shot));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("first frame after"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("first complete frame"), std::string::npos) << r.out;
    const maps::Image8 img = maps::to_8bit(maps::load_image(shot).image);
    EXPECT_EQ(img.width, 800);
    EXPECT_EQ(img.height, 450);
    // The same frame as the headless golden: the window shows exactly what the FBO test sees.
    EXPECT_TRUE(test::matches_golden("viewer", "headless_ui_800x450", img, kWindowTolerance));
}

TEST(ViewerWindow, ScriptedRunsReadTheSettingsButNeverWriteThem) {
    REQUIRE_DISPLAY();
    const std::string dir = test::output_dir("viewer");
    const std::string settings = dir + "/window_size_settings.json", shot = dir + "/window_size_shot.png";
    {
        std::ofstream out(settings, std::ios::binary);
        out << "{\"window_width\": 500, \"window_height\": 300, \"mesh\": \"torus\"}\n";
    }
    const auto read_all = [](const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), {});
    };
    const std::string before = read_all(settings);
    const test::CommandResult r = test::run_command(view_command(settings, "--frames 1 --screenshot " + shot));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const maps::Image8 img = maps::to_8bit(maps::load_image(shot).image);
    EXPECT_EQ(img.width, 500) << "the remembered window size is used";
    EXPECT_EQ(img.height, 300);
    EXPECT_EQ(read_all(settings), before) << "a scripted run leaves the user's settings file as it was";
    const std::string fresh = dir + "/never_written_settings.json";
    fs::remove(fresh);
    ASSERT_EQ(test::run_command(view_command(fresh, "--size 320x200 --frames 1")).exit_code, 0);
    EXPECT_FALSE(fs::exists(fresh)) << "nor creates one";
}

TEST(ViewerWindow, MissingFileOnTheCommandLineIsOneClearLine) {
    // Checked before any window opens, so this needs no display.
    const std::string settings = test::output_dir("viewer") + "/unused_settings.json";
    for (const std::string& args : {std::string("--height /no/such/height.png"), std::string("/no/such/height.png"),
                                    std::string("--mesh /no/such/model.obj"), std::string("--bake-high /no/such/high.obj")}) {
        const test::CommandResult r = test::run_command(view_command(settings, args));
        EXPECT_EQ(r.exit_code, 1) << args;
        EXPECT_EQ(test::line_count(r.err), 1) << r.err;
        EXPECT_NE(r.err.find("/no/such/"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("file not found"), std::string::npos) << r.err;
    }
    const test::CommandResult usage = test::run_command(view_command(settings, "--layout diagonal"));
    EXPECT_EQ(usage.exit_code, 2);
    EXPECT_NE(usage.err.find("--layout: unknown layout 'diagonal'"), std::string::npos) << usage.err;
}

TEST(ViewerWindow, NoDisplayIsOneClearLine) {
    const test::CommandResult r = test::run_command("env -u DISPLAY " + test::relief_binary() + " view --frames 1 --settings " +
                                                    test::output_dir("viewer") + "/nodisplay_settings.json");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(test::line_count(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("no DISPLAY"), std::string::npos) << r.err;
}
