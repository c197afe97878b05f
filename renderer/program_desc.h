// SPDX-License-Identifier: MIT
#pragma once
// What a GL program is made of, as plain data (GL-free, so technique declarations can list their programs
// without including GL): stage files relative to the shader root and variant defines. ShaderLibrary
// (renderer/shader_loader.h) builds one.
#include <string>
#include <vector>

namespace relief::renderer {

/// One program: stage files relative to the shader root (empty = stage absent) and variant defines
/// ("NAME" or "NAME VALUE").
struct ProgramDesc {
    // Every member has an initialiser, so rows may name only the stages they have ({.label = ..., .vertex = ...}).
    std::string label{};
    std::string vertex{}, tess_control{}, tess_eval{}, geometry{}, fragment{};
    std::vector<std::string> defines{};
};

struct ShaderLibrary;  // renderer/shader_loader.h

}  // namespace relief::renderer
