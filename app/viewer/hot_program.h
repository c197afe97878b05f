// SPDX-License-Identifier: MIT
#pragma once
// A GL program that rebuilds itself when one of its shader files changes on disk. A failed rebuild keeps
// the last good program in use and holds the compiler's log (already mapped to shaders/file:line by
// renderer/shader_loader) for the viewer to show on screen.
#include "renderer/shader_loader.h"

#include <filesystem>
#include <string>
#include <vector>

namespace relief::viewer {

class HotProgram {
public:
    HotProgram() = default;
    /// Builds now, or on the first ensure_built() when `lazy` (programs only some views need stay unbuilt,
    /// which keeps the time to first frame short).
    HotProgram(const renderer::ShaderLibrary& library, renderer::ProgramDesc desc, bool lazy = false);

    /// Builds the program if it was never built; returns ok().
    bool ensure_built();
    GLuint id() const { return program_.id(); }
    bool ok() const { return bool(program_); }
    bool built() const { return built_; }
    const std::string& error() const { return error_; }  ///< empty when the last build succeeded
    const renderer::ProgramDesc& desc() const { return desc_; }
    /// Every file the program was built from (stage files and their includes), relative to the shader root.
    const std::vector<std::string>& files() const { return files_; }

    /// Rebuilds when any file's modification time changed since the last build. Returns true if it tried.
    bool reload_if_changed();
    /// Rebuilds now.
    void rebuild();

private:
    void record_files();
    const renderer::ShaderLibrary* library_ = nullptr;
    bool built_ = false;
    renderer::ProgramDesc desc_;
    renderer::gl::Program program_;
    std::string error_;
    std::vector<std::string> files_;
    std::vector<std::filesystem::file_time_type> stamps_;
};

/// Every file behind `desc` (stages and includes), relative to the library's root; unreadable stages are skipped.
std::vector<std::string> program_files(const renderer::ShaderLibrary& library, const renderer::ProgramDesc& desc);

}  // namespace relief::viewer
