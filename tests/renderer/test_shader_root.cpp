// SPDX-License-Identifier: MIT
// Finding Relief's shaders at run time (renderer/shader_loader.h): the environment variable first, then
// share/relief/shaders above the executable's folder, never a path compiled in.
#include "core/error.h"
#include "renderer/shader_loader.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

namespace fs = std::filesystem;
using relief::renderer::find_shader_root;

namespace {

// A prefix with PREFIX/share/relief/shaders/common/shared_layout.h and PREFIX/bin/.
fs::path make_prefix(const std::string& name) {
    const fs::path prefix = fs::path(relief::test::output_dir("shader_root")) / name;
    fs::remove_all(prefix);
    fs::create_directories(prefix / "share/relief/shaders/common");
    fs::create_directories(prefix / "bin");
    std::ofstream(prefix / "share/relief/shaders/common/shared_layout.h") << "// marker\n";
    return prefix;
}

}  // namespace

TEST(ShaderRoot, InstalledLayoutBesideTheExecutable) {
    const fs::path prefix = make_prefix("installed");
    EXPECT_EQ(find_shader_root(nullptr, prefix / "bin"), (prefix / "share/relief/shaders").string());
    EXPECT_EQ(find_shader_root("", prefix / "bin"), (prefix / "share/relief/shaders").string());
}

TEST(ShaderRoot, BuildTreeTestBinariesTwoFoldersDown) {
    const fs::path prefix = make_prefix("buildtree");
    fs::create_directories(prefix / "tests/bake");
    EXPECT_EQ(find_shader_root(nullptr, prefix / "tests/bake"), (prefix / "share/relief/shaders").string());
}

TEST(ShaderRoot, EnvironmentVariableWins) {
    const fs::path installed = make_prefix("env-installed"), other = make_prefix("env-other");
    const std::string env = (other / "share/relief/shaders").string();
    EXPECT_EQ(find_shader_root(env.c_str(), installed / "bin"), env);
}

TEST(ShaderRoot, EnvironmentVariableNamingNoShaderFolderIsAnError) {
    const fs::path prefix = make_prefix("env-bad");
    const std::string bad = (prefix / "bin").string();
    try {
        find_shader_root(bad.c_str(), prefix / "bin");
        FAIL() << "expected relief::Error";
    } catch (const relief::Error& e) {
        EXPECT_NE(std::string(e.what()).find("RELIEF_SHADER_DIR: " + bad), std::string::npos) << e.what();
    }
}

TEST(ShaderRoot, NoShadersSaysWhereItLooked) {
    const fs::path prefix = make_prefix("none");
    fs::remove_all(prefix / "share");
    try {
        find_shader_root(nullptr, prefix / "bin");
        FAIL() << "expected relief::Error";
    } catch (const relief::Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("RELIEF_SHADER_DIR"), std::string::npos) << what;
        EXPECT_NE(what.find((prefix / "share/relief/shaders").string()), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
}

TEST(ShaderRoot, TheBuildTreeFindsTheSourceShaders) {
    // This test binary is in build/tests/; build/share/relief/shaders links to the source folder.
    if (std::getenv("RELIEF_SHADER_DIR")) GTEST_SKIP() << "RELIEF_SHADER_DIR is set";
    const std::string root = relief::renderer::default_shader_root();
    EXPECT_TRUE(fs::equivalent(root, relief::test::source_dir() + "/shaders")) << root;
}
