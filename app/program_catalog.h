// SPDX-License-Identifier: MIT
#pragma once
// Every GL program Relief can build, with every variant: the shader test compiles and links all of them
// against the real driver. A new program (a technique's, the viewer's) must be listed here.
#include "renderer/shader_loader.h"

#include <vector>

namespace relief::app {

std::vector<renderer::ProgramDesc> all_programs();

}  // namespace relief::app
