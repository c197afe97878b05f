// SPDX-License-Identifier: MIT
// `relief render --capture F.rdc` (issue 12 item 8): a RenderDoc capture of one frame of the panes, opened with
// the renderdoc Python module (tests/lab/count_draws.py), one draw per pane. Skipped, with the reason, where
// RenderDoc is not installed or does not hook the headless EGL context (Mesa's surfaceless platform here).
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

using namespace relief;

TEST(LabCapture, RenderDocCaptureHasOneDrawPerPane) {
    const std::string dir = test::output_dir("lab_capture");
    const std::string rdc = dir + "/panes.rdc";
    std::filesystem::remove(rdc);
    // Preloaded as well, in case RenderDoc hooks only what it sees from the start.
    const std::string command = "env -u DISPLAY LD_PRELOAD=librenderdoc.so " + test::relief_binary() +
                                " render --pane phong --pane pom --size 64x32 --quiet --capture " + rdc + " --out " +
                                dir + "/panes.png";
    const test::CommandResult r = test::run_command(command);
    if (r.exit_code != 0) {
        for (const char* reason : {"RenderDoc is not installed", "did not hook", "no in-app API", "built without"})
            if (r.err.find(reason) != std::string::npos) GTEST_SKIP() << "RenderDoc cannot capture here: " << r.err;
        FAIL() << r.err;
    }
    ASSERT_TRUE(std::filesystem::exists(rdc));
    const test::CommandResult count =
        test::run_command("/usr/bin/python3 " + std::string(RELIEF_SOURCE_DIR) + "/tests/lab/count_draws.py " + rdc);
    if (count.exit_code != 0 && count.err.find("cannot replay") != std::string::npos && !std::getenv("DISPLAY"))
        GTEST_SKIP() << "the capture is written, but RenderDoc's replay needs an X display here: " << count.err;
    ASSERT_EQ(count.exit_code, 0) << count.err;
    // The captured frame is renderer::render_pane_jobs with one timed frame: each pane's timed draw and its
    // image draw, then the truth reference's (seen with RenderDoc 1.24 on Xvfb + llvmpipe: 1536, 1536, 1536,
    // 1536 and 6291456 indices).
    EXPECT_EQ(std::stoi(count.out), 2 * 2 + 1) << "two draws per pane (Phong, POM) and the truth's";
}
