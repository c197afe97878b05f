// SPDX-License-Identifier: MIT
#pragma once
// GLSL loading with Relief's own #include, compile-time variants as #define lines, and compiler logs
// mapped back to file:line.
#include "renderer/gl/objects.h"
#include "renderer/program_desc.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace relief::renderer {

/// A shader failed to compile or link; what() holds the driver's log with every location rewritten as
/// "shaders/path/file.frag:LINE".
class ShaderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct PreprocessedShader {
    std::string text;                ///< one string with #line directives
    std::vector<std::string> files;  ///< source-string number → path relative to the shader root
};

/// Reads `path` (relative to `root`), puts `defines` right after its #version line, and expands
/// `#include "file"` (relative to the including file, then to root; each file once). Throws ShaderError
/// naming file:line for a missing include, a cycle, or a missing #version.
PreprocessedShader preprocess_shader(const std::string& root, const std::string& path,
                                     const std::vector<std::string>& defines);

/// Rewrites Mesa ("0:12(5): error") and NVIDIA ("0(12) : error") log locations to "file:line".
std::string map_shader_log(const std::string& log, const std::vector<std::string>& files);

/// The shader root a program is built from (default_shader_root() for Relief's own shaders).
struct ShaderLibrary {
    std::string root;
    gl::Program build(const ProgramDesc& desc) const;  ///< throws ShaderError with mapped logs
};

/// Relief's own shader folder, found at run time: $RELIEF_SHADER_DIR when set, else share/relief/shaders in
/// one of the three folders above the executable's (PREFIX/bin/relief -> PREFIX/share/relief/shaders; the
/// build tree has the same layout). Throws relief::Error saying where it looked.
std::string default_shader_root();
/// The rule of default_shader_root() with its inputs given (tests).
std::string find_shader_root(const char* env_value, const std::filesystem::path& exe_dir);

}  // namespace relief::renderer
