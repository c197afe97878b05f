// SPDX-License-Identifier: MIT
#include "renderer/shader_loader.h"

#include "core/atomic_file.h"
#include "core/error.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

namespace relief::renderer {

namespace fs = std::filesystem;

namespace {

// The folder holding the running executable (Linux: /proc/self/exe); empty when it cannot be read.
fs::path executable_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

bool is_shader_root(const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / "common" / "shared_layout.h", ec);
}

}  // namespace

std::string find_shader_root(const char* env_value, const fs::path& exe_dir) {
    if (env_value != nullptr && *env_value != '\0') {
        if (!is_shader_root(env_value))
            throw Error(std::string("RELIEF_SHADER_DIR: ") + env_value +
                        " is not a Relief shader folder (no common/shared_layout.h)");
        return env_value;
    }
    // Installed: PREFIX/bin/relief -> PREFIX/share/relief/shaders. Build tree: build/app/relief and the test
    // binaries in build/tests/<lib>/ find build/share/relief/shaders (a link to the source shaders made at
    // configure time), so no source path is compiled in and an installed tree can be moved.
    std::string looked;
    fs::path dir = exe_dir;
    for (int up = 0; up < 3 && !dir.empty(); ++up) {
        dir = dir.parent_path();
        const fs::path candidate = dir / "share" / "relief" / "shaders";
        if (is_shader_root(candidate)) return candidate.string();
        looked += (looked.empty() ? "" : ", ") + candidate.string();
        if (dir == dir.root_path()) break;
    }
    throw Error("cannot find Relief's shaders: set RELIEF_SHADER_DIR (looked in " +
                (looked.empty() ? std::string("no folder: the executable's path is unknown") : looked) + ")");
}

std::string default_shader_root() { return find_shader_root(std::getenv("RELIEF_SHADER_DIR"), executable_dir()); }

namespace {

struct Expander {
    std::string root;
    std::vector<std::string> files;
    std::set<std::string> included;
    std::vector<std::string> stack;

    int file_index(const std::string& rel) {
        files.push_back(rel);
        return int(files.size() - 1);
    }

    std::string resolve(const std::string& from, const std::string& name, const std::string& where) {
        const fs::path sibling = fs::path(from).parent_path() / name;
        if (fs::exists(fs::path(root) / sibling)) return sibling.lexically_normal().string();
        if (fs::exists(fs::path(root) / name)) return fs::path(name).lexically_normal().string();
        throw ShaderError(where + ": #include \"" + name + "\" not found (searched next to the file and in " + root + ")");
    }

    // Appends the lines of `rel` to out; `defines` go after #version (top-level file only).
    void expand(const std::string& rel, std::ostringstream& out, const std::vector<std::string>* defines) {
        std::string text;
        try {
            text = read_text_file((fs::path(root) / rel).string());
        } catch (const Error&) {
            throw ShaderError(rel + ": cannot read shader file");
        }
        const int index = file_index(rel);
        stack.push_back(rel);
        std::istringstream in(text);
        std::string line;
        int line_no = 0;
        bool saw_version = false;
        static const std::regex include_re(R"(^\s*#\s*include\s+\"([^\"]+)\"\s*$)");
        static const std::regex version_re(R"(^\s*#\s*version\b.*)");
        if (!defines) out << "#line 1 " << index << "\n";
        while (std::getline(in, line)) {
            ++line_no;
            std::smatch m;
            if (defines && !saw_version) {
                if (std::regex_match(line, version_re)) {
                    saw_version = true;
                    out << line << "\n";
                    for (const std::string& d : *defines) out << "#define " << d << "\n";
                    out << "#line " << line_no + 1 << " " << index << "\n";
                    continue;
                }
                if (line.find_first_not_of(" \t\r") != std::string::npos && line.rfind("//", 0) != 0) {
                    throw ShaderError(rel + ":" + std::to_string(line_no) + ": a stage file must start with #version");
                }
                out << "\n";
                continue;
            }
            if (std::regex_match(line, m, include_re)) {
                const std::string where = rel + ":" + std::to_string(line_no);
                const std::string target = resolve(rel, m[1].str(), where);
                for (const std::string& s : stack) {
                    if (s == target) throw ShaderError(where + ": #include cycle through " + target);
                }
                if (included.insert(target).second) expand(target, out, nullptr);
                out << "#line " << line_no + 1 << " " << index << "\n";
                continue;
            }
            out << line << "\n";
        }
        if (defines && !saw_version) throw ShaderError(rel + ": no #version line");
        stack.pop_back();
    }
};

GLenum stage_enum(int i) {
    static const GLenum stages[] = {GL_VERTEX_SHADER, GL_TESS_CONTROL_SHADER, GL_TESS_EVALUATION_SHADER,
                                    GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER};
    return stages[i];
}

}  // namespace

PreprocessedShader preprocess_shader(const std::string& root, const std::string& path,
                                     const std::vector<std::string>& defines) {
    Expander e{root, {}, {}, {}};
    std::ostringstream out;
    e.included.insert(fs::path(path).lexically_normal().string());
    e.expand(fs::path(path).lexically_normal().string(), out, &defines);
    return {out.str(), e.files};
}

std::string map_shader_log(const std::string& log, const std::vector<std::string>& files) {
    // Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error ...".
    static const std::regex mesa(R"((^|\n)(\d+):(\d+)\((\d+)\))");
    static const std::regex nvidia(R"((^|\n)(\d+)\((\d+)\))");
    auto name = [&](const std::string& idx) {
        const size_t i = std::stoul(idx);
        return i < files.size() ? files[i] : ("<source " + idx + ">");
    };
    std::string out;
    std::smatch m;
    std::string rest = log;
    while (std::regex_search(rest, m, mesa)) {
        out += m.prefix().str() + m[1].str() + name(m[2]) + ":" + m[3].str() + ":" + m[4].str();
        rest = m.suffix().str();
    }
    out += rest;
    rest = out;
    out.clear();
    while (std::regex_search(rest, m, nvidia)) {
        out += m.prefix().str() + m[1].str() + name(m[2]) + ":" + m[3].str();
        rest = m.suffix().str();
    }
    return out + rest;
}

gl::Program ShaderLibrary::build(const ProgramDesc& desc) const {
    const std::string* stages[] = {&desc.vertex, &desc.tess_control, &desc.tess_eval, &desc.geometry, &desc.fragment};
    gl::Program program(glCreateProgram());
    program.label(desc.label);
    std::vector<gl::Shader> shaders;
    std::vector<std::string> all_files;
    for (int i = 0; i < 5; ++i) {
        if (stages[i]->empty()) continue;
        const PreprocessedShader src = preprocess_shader(root, *stages[i], desc.defines);
        gl::Shader shader(glCreateShader(stage_enum(i)));
        shader.label(*stages[i]);
        const char* text = src.text.c_str();
        glShaderSource(shader.id(), 1, &text, nullptr);
        glCompileShader(shader.id());
        GLint ok = 0;
        glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
        if (!ok) {
            GLint len = 0;
            glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &len);
            std::string log(size_t(std::max(len, 1)), '\0');
            glGetShaderInfoLog(shader.id(), len, nullptr, log.data());
            log.resize(std::strlen(log.c_str()));
            throw ShaderError(desc.label + ": " + *stages[i] + " failed to compile:\n" + map_shader_log(log, src.files));
        }
        glAttachShader(program.id(), shader.id());
        shaders.push_back(std::move(shader));
        all_files.insert(all_files.end(), src.files.begin(), src.files.end());
    }
    if (shaders.empty()) throw ShaderError(desc.label + ": program has no stages");
    glLinkProgram(program.id());
    GLint ok = 0;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    for (const gl::Shader& s : shaders) glDetachShader(program.id(), s.id());
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &len);
        std::string log(size_t(std::max(len, 1)), '\0');
        glGetProgramInfoLog(program.id(), len, nullptr, log.data());
        log.resize(std::strlen(log.c_str()));
        throw ShaderError(desc.label + ": link failed:\n" + log);
    }
    return program;
}

}  // namespace relief::renderer
