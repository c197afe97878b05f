// SPDX-License-Identifier: MIT
#include "app/viewer/hot_program.h"

#include <algorithm>

namespace relief::viewer {

namespace fs = std::filesystem;

std::vector<std::string> program_files(const renderer::ShaderLibrary& library, const renderer::ProgramDesc& desc) {
    std::vector<std::string> files;
    for (const std::string* stage : {&desc.vertex, &desc.tess_control, &desc.tess_eval, &desc.geometry, &desc.fragment}) {
        if (stage->empty()) continue;
        try {
            for (const std::string& f : renderer::preprocess_shader(library.root, *stage, desc.defines).files) {
                if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
            }
        } catch (const renderer::ShaderError&) {
            // A broken include still leaves the stage file itself worth watching.
            if (std::find(files.begin(), files.end(), *stage) == files.end()) files.push_back(*stage);
        }
    }
    return files;
}

HotProgram::HotProgram(const renderer::ShaderLibrary& library, renderer::ProgramDesc desc, bool lazy)
    : library_(&library), desc_(std::move(desc)) {
    if (!lazy) rebuild();
}

bool HotProgram::ensure_built() {
    if (!built_) rebuild();
    return ok();
}

void HotProgram::record_files() {
    files_ = program_files(*library_, desc_);
    stamps_.clear();
    for (const std::string& f : files_) {
        std::error_code ec;
        stamps_.push_back(fs::last_write_time(fs::path(library_->root) / f, ec));
    }
}

void HotProgram::rebuild() {
    if (!library_) return;
    built_ = true;
    record_files();
    try {
        renderer::gl::Program fresh = library_->build(desc_);
        program_ = std::move(fresh);
        error_.clear();
    } catch (const renderer::ShaderError& e) {
        error_ = e.what();  // the last good program stays in program_
    }
}

bool HotProgram::reload_if_changed() {
    if (!library_ || !built_) return false;
    for (size_t i = 0; i < files_.size(); ++i) {
        std::error_code ec;
        const auto t = fs::last_write_time(fs::path(library_->root) / files_[i], ec);
        if (t != stamps_[i]) {
            rebuild();
            return true;
        }
    }
    return false;
}

}  // namespace relief::viewer
