// SPDX-License-Identifier: MIT
#pragma once
// The viewer's basis-angle debug view (issue 12 item 7): renderer::BasisAngleView of the technique scene's mesh
// from the pane's camera, coloured with its legend and mean / max (renderer::basis_angle_heat_map) and written
// into the pane's colour, as `relief render --debug basis-angle` writes its PNG. Its program is built on first
// use; a shader error becomes a message once (F5 / hot reload do not rebuild it).
#include "app/viewer/messages.h"
#include "renderer/basis_angle.h"
#include "renderer/render_target.h"
#include "renderer/technique_scene.h"

#include <memory>
#include <string>

namespace relief::viewer {

class BasisAnglePane {
public:
    explicit BasisAnglePane(const renderer::ShaderLibrary& library) : library_(library) {}
    /// Draws into `target` (its size); nothing without a scene.
    void draw(const renderer::TechniqueScene* scene, const renderer::SceneView& view, renderer::RenderTarget& target,
              MessageLog& messages);
    /// The angles of the last draw (tests).
    const renderer::BasisAngleImage& last() const { return last_; }

private:
    const renderer::ShaderLibrary& library_;
    std::unique_ptr<renderer::BasisAngleView> view_;
    bool failed_ = false;
    std::string mesh_key_;  ///< the scene's cache key whose mesh view_ holds
    renderer::BasisAngleImage last_;
};

}  // namespace relief::viewer
