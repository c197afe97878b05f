// SPDX-License-Identifier: MIT
#pragma once
// GLSL loading with Relief's own #include, compile-time variants as #define lines, and compiler logs
// mapped back to file:line.
#include "renderer/gl/objects.h"
#include "renderer/program_desc.h"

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


/// The shader root a program is built from; Relief's own shaders are at RELIEF_SHADER_DIR.
struct ShaderLibrary {
    std::string root;
    gl::Program build(const ProgramDesc& desc) const;  ///< throws ShaderError with mapped logs
};

std::string default_shader_root();

}  // namespace relief::renderer
