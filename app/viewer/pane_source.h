// SPDX-License-Identifier: MIT
#pragma once
// One kind of pane the viewer can show: a technique from the registry (renderer/technique.h) or the
// foundation's basic shading. The viewer renders each selected pane into its own target every frame.
#include "mesh/mesh.h"
#include "renderer/gpu_mesh.h"
#include "renderer/scene.h"
#include "renderer/shader_loader.h"

#include <memory>
#include <string>
#include <vector>

namespace relief::viewer {

/// What a pane draws with; the pane's render target is bound, cleared, and the scene uniforms are bound.
struct PaneDrawContext {
    const renderer::SceneView& view;
    const mesh::Mesh& mesh;
    const renderer::GpuMesh& gpu_mesh;
    GLuint height_texture = 0, normal_texture = 0, albedo_texture = 0;
    int width = 0, height = 0;
};

class PaneSource {
public:
    virtual ~PaneSource() = default;
    virtual std::string id() const = 0;
    virtual std::string name() const = 0;
    /// A paragraph for students: what the technique does and what to look for.
    virtual std::string explanation() const = 0;
    virtual bool is_ground_truth() const { return false; }
    /// Draws into the bound target. Must not throw for shader problems: it keeps its last good programs
    /// and reports the problem in error().
    virtual void draw(const PaneDrawContext& context) = 0;
    virtual std::string error() const { return {}; }
    /// Triangles rasterised by the last draw (after tessellation where the technique knows it).
    virtual size_t triangles(const PaneDrawContext& context) const { return context.mesh.triangle_count(); }
    /// Rebuilds programs whose files changed on disk (hot reload).
    virtual void reload_changed_shaders() {}
    /// ImGui controls for every declared parameter; returns true if a value changed.
    virtual bool draw_parameter_controls() { return false; }
    /// "key=value" overrides (as `--set id.key=value` gives them); throws relief::Error naming key and range.
    virtual void set_parameter(const std::string& key, const std::string& value);
    /// Current values as "key" → "value" text (saved in the settings file).
    virtual std::vector<std::pair<std::string, std::string>> parameter_values() const { return {}; }
};

/// The foundation's shading (renderer/basic_scene.h) as panes "basic.flat", "basic.blinn-phong", "basic.phong".
std::vector<std::unique_ptr<PaneSource>> make_basic_pane_sources(const renderer::ShaderLibrary& library);

}  // namespace relief::viewer
