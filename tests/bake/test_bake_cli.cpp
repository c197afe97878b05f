// SPDX-License-Identifier: MIT
// `relief bake`: end to end through the binary; bad input gives one clear line, exit 1, and no output file.
#include "maps/image_io.h"
#include "mesh/mesh_io.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sys/wait.h>

namespace {

struct CliRun {
    int exit_code;
    std::string stdout_text, stderr_text;
};

CliRun run_relief(const std::string& args) {
    // One stderr file per test case: ctest runs the cases in parallel processes.
    const std::string err_path = relief::test::output_dir("bake_cli") + "/stderr_" +
                                 ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
    const std::string cmd = std::string(RELIEF_BINARY) + " " + args + " 2>" + err_path;
    std::FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int status = pclose(p);
    std::string err;
    if (std::FILE* f = std::fopen(err_path.c_str(), "r")) {
        while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) err.append(buf, n);
        std::fclose(f);
    }
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, err};
}

std::string data(const std::string& name) { return relief::test::data_dir() + "/bake/" + name; }
std::string out(const std::string& name) { return relief::test::output_dir("bake_cli") + "/" + name; }

/// Fails a bake that must fail: exit code 1, one line on stderr containing `expected`, and no file at `target`.
void expect_clean_failure(const std::string& args, const std::string& target, const std::string& expected) {
    std::filesystem::remove(target);
    const CliRun r = run_relief(args);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(expected), std::string::npos) << args << "\n" << r.stderr_text;
    // The error itself is one line; a progress bar may precede it only if the bake started.
    EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
    EXPECT_FALSE(std::filesystem::exists(target)) << "partial output written by: " << args;
}

}  // namespace

TEST(BakeCli, HeightBothMethods8And16Bit) {
    for (const std::string method : {"depth", "rays"})
        for (const std::string bits : {"8", "16"}) {
            const std::string path = out("pyramid_" + method + bits + ".png");
            const CliRun r = run_relief("bake height " + data("quad_high.obj") + " --method " + method + " --bits " + bits +
                                 " --resolution 32 --out " + path);
            ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
            const relief::maps::LoadedImage img = relief::maps::load_image(path);
            EXPECT_EQ(img.image.width, 32);
            EXPECT_EQ(img.bits_per_sample, std::stoi(bits));
            // The ridge (z = 0, the middle row) is the highest part: the brightest row.
            EXPECT_GT(img.image.at(16, 16), img.image.at(16, 2));
        }
}

TEST(BakeCli, NormalsHeightAoAndMask) {
    const CliRun r = run_relief("bake normals --low " + data("quad_low.obj") + " --high " + data("quad_high.obj") +
                         " --size 32 --samples 4 --front 0.5 --back 0.5 --out " + out("n.png") + " --height-out " +
                         out("h.png") + " --ao-out " + out("ao.png") + " --mask-out " + out("mask.png"));
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
    EXPECT_NE(r.stdout_text.find("missed"), std::string::npos);
    EXPECT_NE(r.stdout_text.find("Mrays/s"), std::string::npos);
    EXPECT_NE(r.stderr_text.find("100%"), std::string::npos) << "progress bar";
    const relief::maps::LoadedImage n = relief::maps::load_image(out("n.png"));
    // Row 8 lies on the -Z side of the ridge, where the surface falls towards -Z = +v: the (smoothed)
    // normal tilts towards +v, so green (+v) rises above 128 (about 40% of the face's 10-code tilt
    // there, as the ridge vertices' normals are averaged to +Y); red (u) stays at 128.
    const float red = n.image.at(16, 8, 0) * 255.0f, green = n.image.at(16, 8, 1) * 255.0f;
    EXPECT_NEAR(red, 128.0f, 1.0f);
    EXPECT_GT(green, 131.0f);
    EXPECT_LT(green, 140.0f);
    EXPECT_TRUE(std::filesystem::exists(out("h.png")) && std::filesystem::exists(out("ao.png")) && std::filesystem::exists(out("mask.png")));
}

TEST(BakeCli, TerrainToObjAndGltf) {
    ASSERT_EQ(run_relief("bake height " + data("quad_high.obj") + " --method rays --resolution 32 --out " + out("t.png")).exit_code, 0);
    for (const std::string ext : {".obj", ".gltf", ".glb"}) {
        const CliRun r = run_relief("bake terrain " + out("t.png") + " --max-error 0.001 --out " + out("terrain" + ext));
        ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
        const relief::mesh::LoadedMesh m = relief::mesh::load_mesh(out("terrain" + ext));
        EXPECT_GT(m.mesh.triangle_count(), 2u);
        EXPECT_TRUE(m.report.had_uvs);
    }
}

TEST(BakeCli, BadInputIsOneLineExitOneAndNothingWritten) {
    const std::string target = out("never.png");
    const std::string high = " --high " + data("quad_high.obj") + " --size 16 --out " + target;
    expect_clean_failure("bake normals --low " + data("missing.obj") + high, target, "missing.obj: no such file");
    expect_clean_failure("bake normals --low " + data("no_triangles.obj") + high, target, "no_triangles.obj: no triangles");
    expect_clean_failure("bake normals --low " + data("nan_vertex.obj") + high, target, "nan_vertex.obj: vertex 1 has a non-finite");
    expect_clean_failure("bake normals --low " + data("no_uvs.obj") + high, target,
                         "no_uvs.obj: has no UVs (needed for baking onto its UV layout)");
    expect_clean_failure("bake normals --low " + data("zero_area_uvs.obj") + high, target, "every UV triangle has zero area");
    expect_clean_failure("bake normals --low " + data("quad_low.obj") + " --cage " + data("cage_mismatch.obj") + high, target,
                         "cage: topology differs from the low-poly");
    expect_clean_failure("bake height " + data("garbage.glb") + " --out " + target, target, "garbage.glb: ");
    expect_clean_failure("bake height " + data("no_triangles.obj") + " --out " + target, target, "no triangles");
    expect_clean_failure("bake terrain " + data("missing.png") + " --out " + out("never.obj"), out("never.obj"), "missing.png");
}

TEST(BakeCli, UsageErrorsExitTwo) {
    EXPECT_EQ(run_relief("bake sideways").exit_code, 2);
    EXPECT_EQ(run_relief("bake height " + data("quad_high.obj") + " --resolution 8 --out " + out("x.png")).exit_code, 2);
    EXPECT_EQ(run_relief("bake normals --low a --high b --samples 3 --out " + out("x.png")).exit_code, 2);
    EXPECT_EQ(run_relief("bake terrain x.png --out " + out("x.stl")).exit_code, 2);
}

// Each mode takes only its own flags (they are generated from the bake library's declarations): a normals
// setting given to `bake height` is a usage error naming the flag, not silently ignored.
TEST(BakeCli, EachModeAcceptsOnlyItsOwnFlags) {
    const CliRun wrong = run_relief("bake height " + data("quad_high.obj") + " --samples 4 --out " + out("x.png"));
    EXPECT_EQ(wrong.exit_code, 2);
    const std::string first = wrong.stderr_text.substr(0, wrong.stderr_text.find('\n'));
    EXPECT_EQ(first, "relief bake: --samples: not a flag of 'bake height' (its flags: --out, --direction, --allow-outside-files, --resolution, --method, "
                     "--bits, --ray-distance, --neutral)");
    EXPECT_FALSE(std::filesystem::exists(out("x.png")));
    EXPECT_EQ(run_relief("bake normals --low a --high b --resolution 32 --out " + out("x.png")).exit_code, 2);
    EXPECT_EQ(run_relief("bake terrain x.png --size 16 --out " + out("x.obj")).exit_code, 2);
    EXPECT_EQ(run_relief("bake normals --low a --high b --size 16x9000 --out " + out("x.png")).exit_code, 2) << "each side checked";
    // The library names the setting; the CLI adds the "--".
    const CliRun samples = run_relief("bake normals --low a --high b --samples 3 --out " + out("x.png"));
    EXPECT_EQ(samples.exit_code, 2);
    EXPECT_EQ(samples.stderr_text.substr(0, samples.stderr_text.find('\n')), "relief bake: --samples: must be 1, 4 or 16, not '3'");
    // --help is generated from the same declarations, each flag with its modes, range and default.
    const CliRun help = run_relief("bake --help");
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.stdout_text.find("--samples 1|4|16"), std::string::npos) << help.stdout_text;
    EXPECT_NE(help.stdout_text.find("normals: rays per texel (a 1x1, 2x2 or 4x4 grid inside the texel) (default 1)"), std::string::npos)
        << help.stdout_text;
    EXPECT_NE(help.stdout_text.find("normals: map side in texels (the CLI also takes WxH) (16..8192, default 1024)"), std::string::npos);
    EXPECT_NE(help.stdout_text.find("height, normals, terrain: "), std::string::npos) << "--out is shared";
}

TEST(BakeCli, CageBakeWorks) {
    const CliRun r = run_relief("bake normals --low " + data("quad_low.obj") + " --high " + data("quad_high.obj") + " --cage " +
                         data("quad_cage.obj") + " --size 16 --back 0.5 --out " + out("cage.png"));
    EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
    EXPECT_NE(r.stdout_text.find("0 missed"), std::string::npos) << r.stdout_text;
}
