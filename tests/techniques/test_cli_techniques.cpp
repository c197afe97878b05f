// SPDX-License-Identifier: MIT
// `relief render --techniques` and `relief bench` as a user runs them: outputs, one-line errors.
#include "maps/image_io.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace relief;
namespace fs = std::filesystem;

namespace {
const std::string kRelief = test::relief_binary();
}

TEST(CliTechniques, RendersALabelledGridWithNumbers) {
    const std::string out = test::output_dir("cli_techniques") + "/grid.png";
    fs::remove(out);
    const auto r = test::run_command(
        "env -u DISPLAY " + kRelief +
        " render --techniques phong,pom --layout grid --size 192x96 --set truth.texels_per_vertex=64 --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("cpu-glfinish"), std::string::npos) << "llvmpipe timings say where they came from: " << r.out;
    EXPECT_NE(r.out.find("pom"), std::string::npos);
    const maps::LoadedImage img = maps::load_image(out);
    EXPECT_EQ(img.image.width, 192);
    EXPECT_EQ(img.image.height, 96);
}

TEST(CliTechniques, BadTechniqueOrParameterIsOneLineListingTheValidOnes) {
    const std::string out = test::output_dir("cli_techniques") + "/bad.png";
    const auto unknown = test::run_command(kRelief + " render --techniques phong,warp --out " + out);
    EXPECT_EQ(unknown.exit_code, 2);  // a usage error: the line, then "see relief render --help"
    EXPECT_EQ(test::line_count(unknown.err), 2) << unknown.err;
    EXPECT_NE(unknown.err.find("unknown technique 'warp' (valid: flat, phong,"), std::string::npos) << unknown.err;

    const auto range = test::run_command(kRelief + " render --techniques pom --set pom.max_steps=999 --out " + out);
    EXPECT_EQ(range.exit_code, 2);
    EXPECT_EQ(test::line_count(range.err), 2) << range.err;
    EXPECT_NE(range.err.find("pom.max_steps: must be a whole number in 1..256, not '999'"), std::string::npos) << range.err;

    const auto key = test::run_command(kRelief + " render --techniques pom --set pom.stepz=9 --out " + out);
    EXPECT_EQ(key.exit_code, 2);
    EXPECT_NE(key.err.find("unknown parameter 'stepz' (valid: min_steps (int 1..256), max_steps"), std::string::npos) << key.err;
    EXPECT_FALSE(fs::exists(out)) << "a failed render wrote an image";
}

TEST(CliTechniques, BenchWritesJsonCsvAndChart) {
    const std::string dir = test::output_dir("cli_bench");
    for (const char* f : {"bench.json", "bench.csv", "bench_chart.png"}) fs::remove(dir + "/" + f);
    const auto r = test::run_command("env -u DISPLAY " + kRelief +
                                     " bench --techniques flat,bump --size 64x48 --warmup 0 --frames 2 "
                                     "--set truth.texels_per_vertex=256 --out-dir " +
                                     dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ifstream csv(dir + "/bench.csv");
    std::string header, line;
    std::getline(csv, header);
    EXPECT_NE(header.find("median_ms,p95_ms,ratio_to_phong"), std::string::npos) << header;
    int rows = 0;
    while (std::getline(csv, line)) ++rows;
    EXPECT_EQ(rows, 3) << "phong (the ratio's peer) is added to flat and bump";
    std::stringstream json;
    json << std::ifstream(dir + "/bench.json").rdbuf();
    EXPECT_NE(json.str().find("\"timing_source\""), std::string::npos);
    EXPECT_NE(json.str().find("\"renderer\""), std::string::npos);
    EXPECT_TRUE(fs::exists(dir + "/bench_chart.png"));
}

namespace {
/// The error columns (err, >thr, sil, shade, uv) of pane `id`'s line in a `render --techniques` table.
std::string error_columns(const std::string& table, const std::string& id) {
    std::istringstream lines(table);
    for (std::string line; std::getline(lines, line);) {
        std::istringstream fields(line);
        std::string pane, ms, source, columns, f;
        fields >> pane >> ms >> source;
        if (pane != id) continue;
        for (int i = 0; i < 5 && fields >> f; ++i) columns += f + " ";
        return columns;
    }
    return "no line for " + id;
}

/// Pixels of the wireframe colour (renderer::kPaneWireColor: codes 242, 217, 64, within 2) in columns [x0, x1).
int wire_pixels(const maps::ImageF& img, int x0, int x1) {
    const int wire[3] = {242, 217, 64};
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = x0; x < x1; ++x) {
            bool match = true;
            for (int c = 0; c < 3; ++c) match = match && std::abs(std::lround(img.at(x, y, c) * 255.0f) - wire[c]) <= 2;
            n += match;
        }
    return n;
}
}  // namespace

// --wireframe draws each pane's triangles (tessellation's generated ones) over its picture; the errors are the
// picture's own, as without it.
TEST(CliTechniques, WireframeLinesEveryPaneAndKeepsTheErrors) {
    const std::string dir = test::output_dir("cli_wireframe");
    const std::string args =
        " render --techniques phong,tess --set tess.level=2 --set truth.texels_per_vertex=64 "
        "--size 256x128 --no-labels --deterministic --out ";
    const auto plain = test::run_command("env -u DISPLAY " + kRelief + args + dir + "/plain.png");
    const auto lined = test::run_command("env -u DISPLAY " + kRelief + args + dir + "/lined.png --wireframe");
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    ASSERT_EQ(lined.exit_code, 0) << lined.err;
    for (const char* id : {"phong", "tess"}) {
        EXPECT_EQ(error_columns(lined.out, id), error_columns(plain.out, id)) << id << ":\n" << lined.out;
        EXPECT_EQ(error_columns(lined.out, id).find("n/a"), std::string::npos) << id << " is measured";
    }
    const maps::ImageF a = maps::load_image(dir + "/plain.png").image, b = maps::load_image(dir + "/lined.png").image;
    ASSERT_EQ(b.width, 256);
    for (int pane = 0; pane < 2; ++pane) {  // side by side
        const int x0 = pane * 128, x1 = x0 + 128;
        EXPECT_GT(wire_pixels(b, x0, x1), wire_pixels(a, x0, x1) + 500) << "pane " << pane << " has its lines";
    }
    // A heat map is the error of the picture: lines over it would read as error.
    const auto heat = test::run_command(kRelief + args + dir + "/heat.png --wireframe --heat-map");
    EXPECT_EQ(heat.exit_code, 2);
    EXPECT_NE(heat.err.find("--heat-map: not with --wireframe"), std::string::npos) << heat.err;
}
