// SPDX-License-Identifier: MIT
#pragma once
// The foundation's scene: one mesh, one light, flat or (Blinn-)Phong shading, no maps. The techniques
// (renderer/techniques/) build on the same uniforms, mesh upload and render targets.
#include "maps/image.h"
#include "mesh/mesh.h"
#include "renderer/pane_metrics.h"  // kBackgroundSrgb
#include "renderer/scene.h"
#include "renderer/shader_loader.h"

#include <string>
#include <vector>

namespace relief::renderer {

enum class BasicShading { Flat, BlinnPhong, Phong };
/// Parses "flat", "blinn-phong", "phong"; throws relief::Error listing the valid names.
BasicShading parse_basic_shading(const std::string& name);

/// Programs the basic scene uses (the shader test links every one of them).
std::vector<ProgramDesc> basic_scene_programs();

/// Renders `mesh` seen by `view` at width x height into an offscreen target and reads it back (RGBA8,
/// sRGB codes, top row first). Needs a current context.
maps::Image8 render_basic_scene(const ShaderLibrary& shaders, const mesh::Mesh& mesh, SceneView view,
                                BasicShading shading, int width, int height);

}  // namespace relief::renderer
