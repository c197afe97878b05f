// SPDX-License-Identifier: MIT
// `relief render --techniques` and `relief bench` as a user runs them: outputs, one-line errors.
#include "maps/image_io.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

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
