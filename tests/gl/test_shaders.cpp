// SPDX-License-Identifier: MIT
// Every GLSL program Relief builds, with every variant, compiles and links against the real driver; every
// stage file under shaders/ belongs to some program; and the loader's #include and file:line mapping work.
#include "core/atomic_file.h"
#include "app/program_catalog.h"
#include "tests/support/gl_test.h"
#include "tests/support/test_paths.h"

#include <filesystem>
#include <fstream>
#include <set>

using namespace relief;
namespace fs = std::filesystem;

namespace {
const std::set<std::string> kStageExtensions = {".vert", ".tesc", ".tese", ".geom", ".frag", ".comp"};

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}
}  // namespace

namespace relief::renderer {
// Readable test names in ctest's output instead of gtest's byte dump.
void PrintTo(const ProgramDesc& d, std::ostream* os) { *os << d.label; }
}  // namespace relief::renderer

class ShaderPrograms : public test::GlTest, public ::testing::WithParamInterface<renderer::ProgramDesc> {};

TEST_P(ShaderPrograms, CompilesAndLinks) {
    const renderer::ShaderLibrary lib{renderer::default_shader_root()};
    try {
        const renderer::gl::Program p = lib.build(GetParam());
        EXPECT_NE(p.id(), 0u);
        // Packed heights (24/32 bits) are read only by the ".packed" twins (surface.glsl, RELIEF_HEIGHT_PACKED):
        // a branch on u_height_bits in every program, never taken at 16 bits, made llvmpipe's marches 2-4x
        // slower. So u_height_bits is active in no other program, and in the twins, which read heights (or
        // are programs too many), but for the fetch-count view's: some of them count reads whose values no
        // output uses, which the compiler drops.
        const std::string& label = GetParam().label;
        const bool packed_twin = label.size() > 7 && label.compare(label.size() - 7, 7, ".packed") == 0;
        const bool fetch_view = label.find(".fetches") != std::string::npos;
        const GLint bits = glGetUniformLocation(p.id(), "u_height_bits");
        if (!packed_twin) {
            EXPECT_EQ(bits, -1) << label << " has the packed-height path";
        } else if (!fetch_view) {
            EXPECT_GE(bits, 0) << label << " reads no heights";
        }
    } catch (const renderer::ShaderError& e) {
        FAIL() << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Catalog, ShaderPrograms, ::testing::ValuesIn(app::all_programs()), [](const auto& info) {
    std::string n = info.param.label;
    for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n + "_" + std::to_string(info.index);
});

TEST(ShaderCatalog, EveryStageFileBelongsToAProgram) {
    std::set<std::string> used;
    for (const renderer::ProgramDesc& d : app::all_programs()) {
        for (const std::string* s : {&d.vertex, &d.tess_control, &d.tess_eval, &d.geometry, &d.fragment})
            if (!s->empty()) used.insert(*s);
    }
    const fs::path root = renderer::default_shader_root();
    int stage_files = 0;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (!e.is_regular_file() || !kStageExtensions.count(e.path().extension().string())) continue;
        ++stage_files;
        const std::string rel = fs::relative(e.path(), root).string();
        EXPECT_TRUE(used.count(rel)) << rel << " is not built by any program in app/program_catalog.cpp";
    }
    EXPECT_GT(stage_files, 0);
}

class ShaderLoader : public test::GlTest {
protected:
    fs::path root = test::output_dir("shader_loader");
};

TEST_F(ShaderLoader, CompileErrorsNameTheIncludedFileAndLine) {
    write(root / "common/helpers.glsl", "// helper\nfloat helper() {\n    return undefined_symbol;\n}\n");
    write(root / "t/broken.frag",
          "#version 450 core\n#include \"common/helpers.glsl\"\nout vec4 c;\nvoid main() { c = vec4(helper()); }\n");
    const renderer::ShaderLibrary lib{root.string()};
    try {
        lib.build({.label = "broken", .fragment = "t/broken.frag"});
        FAIL() << "a broken shader compiled";
    } catch (const renderer::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("common/helpers.glsl:3"), std::string::npos) << e.what();
    }
}

TEST_F(ShaderLoader, LinesAfterAnIncludeMapToTheIncludingFile) {
    write(root / "common/ok.glsl", "float ok() { return 1.0; }\n");
    write(root / "t/after.frag",
          "#version 450 core\n#include \"common/ok.glsl\"\nout vec4 c;\nvoid main() {\n  c = vec4(ok()) + nope;\n}\n");
    const renderer::ShaderLibrary lib{root.string()};
    try {
        lib.build({.label = "after", .fragment = "t/after.frag", .defines = {"SOME_VARIANT 1"}});
        FAIL();
    } catch (const renderer::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("t/after.frag:5"), std::string::npos) << e.what();
    }
}

TEST_F(ShaderLoader, MissingIncludeAndCycleAreNamed) {
    write(root / "t/missing.frag", "#version 450 core\n#include \"nowhere.glsl\"\nvoid main() {}\n");
    write(root / "t/a.glsl", "#include \"b.glsl\"\n");
    write(root / "t/b.glsl", "#include \"a.glsl\"\n");
    write(root / "t/cycle.frag", "#version 450 core\n#include \"a.glsl\"\nvoid main() {}\n");
    try {
        renderer::preprocess_shader(root.string(), "t/missing.frag", {});
        FAIL();
    } catch (const renderer::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("t/missing.frag:2: #include \"nowhere.glsl\" not found"), std::string::npos) << e.what();
    }
    try {
        renderer::preprocess_shader(root.string(), "t/cycle.frag", {});
        FAIL();
    } catch (const renderer::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("#include cycle"), std::string::npos) << e.what();
    }
}

TEST(ShaderLog, MapsMesaAndNvidiaLocations) {
    const std::vector<std::string> files = {"a.frag", "common/b.glsl"};
    EXPECT_EQ(renderer::map_shader_log("1:7(12): error: x\n0:3(1): warning: y", files),
              "common/b.glsl:7:12: error: x\na.frag:3:1: warning: y");
    EXPECT_EQ(renderer::map_shader_log("1(7) : error C0000: x", files), "common/b.glsl:7 : error C0000: x");
}
