// SPDX-License-Identifier: MIT
#pragma once
// Renders one technique pane for tests: the scene, parameters from `--set`-style strings, an optional camera.
#include "renderer/comparison.h"
#include "renderer/render_target.h"
#include "renderer/shader_loader.h"
#include "renderer/technique_scene.h"
#include "renderer/techniques/registry.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace relief::test {

struct PaneRequest {
    std::string mesh = "plane";
    std::vector<std::string> sets;  ///< "pom.max_steps=32", "scene.heightmap=flat"
    int width = 160, height = 120;
    std::optional<renderer::Camera> camera;
};

/// The pane of technique `id` in an existing scene.
inline maps::Image8 render_technique(const std::string& id, const renderer::TechniqueScene& scene,
                                     const std::map<std::string, renderer::ParamValues>& values, int width, int height) {
    const renderer::ShaderLibrary shaders{renderer::default_shader_root()};
    std::unique_ptr<renderer::Technique> t = renderer::make_technique(id);
    t->build(shaders);
    renderer::RenderTarget target(width, height, "test.pane");
    target.bind();
    renderer::draw_pane(*t, scene, values.at(id), width, height);
    maps::Image8 img = target.read_rgba8();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return img;
}

/// The pane of technique `id` (RGBA8, alpha = coverage). Needs a current context.
inline maps::Image8 render_technique(const std::string& id, const PaneRequest& r) {
    std::map<std::string, renderer::ParamValues> values = renderer::default_param_values();
    renderer::apply_set_arguments(r.sets, values);
    renderer::TechniqueScene scene(r.mesh, values.at("scene"));
    if (r.camera) scene.view().camera = *r.camera;
    return render_technique(id, scene, values, r.width, r.height);
}

/// The truth pane for `r`, rendered once per scene, camera and size within a test process (a truth at one vertex
/// per height texel takes seconds; the technique's own settings do not change it).
inline const maps::Image8& truth_for(const PaneRequest& r) {
    static std::map<std::string, maps::Image8> made;
    std::string key = r.mesh + "|" + std::to_string(r.width) + "x" + std::to_string(r.height);
    for (const std::string& s : r.sets)
        if (s.rfind("scene.", 0) == 0 || s.rfind("truth.", 0) == 0) key += "|" + s;
    if (r.camera) {
        const renderer::Camera& c = *r.camera;
        for (float f : {c.position.x, c.position.y, c.position.z, c.target.x, c.target.y, c.target.z, c.up.x, c.up.y,
                        c.up.z, c.fov_y_degrees, c.ortho_half_height, c.orthographic ? 1.0f : 0.0f})
            key += "|" + std::to_string(f);
    }
    auto it = made.find(key);
    if (it == made.end()) it = made.emplace(key, render_technique("truth", r)).first;
    return it->second;
}

/// Mean |a - b| (linear RGB) over pixels covered by either, against the ground truth rendered the same way.
inline double error_vs_truth(const std::string& id, const PaneRequest& r, double threshold = 0.05) {
    return renderer::measure_error(render_technique(id, r), truth_for(r), threshold).mean_abs_linear;
}

/// A low camera over the default plane: the grazing view where parallax methods matter.
inline renderer::Camera grazing_plane_camera() {
    renderer::Camera c;
    c.position = {0.0f, 0.45f, 1.9f};
    c.target = {0.0f, -0.05f, 0.0f};
    return c;
}

}  // namespace relief::test
