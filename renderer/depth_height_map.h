// SPDX-License-Identifier: MIT
#pragma once
// Height Maker method (a), the renderer's depth buffer (SEED-NOTES 3.4.5): the model drawn with the
// orthographic HeightView of bake/height_from_model.h, near/far from its bounds, and the seed's
// Color = (far - depth)/(far - near)*(levels - 1) computed per fragment at 16 bits. The CPU ray-casting
// method (b) uses the same view and quantiser, so the two agree within one level wherever both hit.
#include "bake/height_from_model.h"
#include "renderer/shader_loader.h"

#include <vector>

namespace relief::renderer {

std::vector<ProgramDesc> depth_height_programs();

/// Renders `mesh` (both faces, depth test) and reads the heights back. Needs a current GL context.
bake::HeightMap render_depth_height_map(const ShaderLibrary& shaders, const mesh::Mesh& mesh, const bake::HeightView& view);

}  // namespace relief::renderer
