// SPDX-License-Identifier: MIT
#include "app/viewer/basis_angle_pane.h"

#include "core/error.h"

namespace relief::viewer {

void BasisAnglePane::draw(const renderer::TechniqueScene* scene, const renderer::SceneView& view,
                          renderer::RenderTarget& target, MessageLog& messages) {
    if (!scene || !program_.ensure_built()) return;  // a build error stays on screen (the viewer's toasts)
    if (!view_ || program_.id() != view_built_from_) {
        // program_ built anew (first use, F5, a changed file): the view builds the same files into its own program.
        view_built_from_ = program_.id();
        try {
            view_ = std::make_unique<renderer::BasisAngleView>(library_);
            mesh_key_.clear();
        } catch (const Error& e) {
            messages.add(MessageLevel::Error, e.what());  // changed again since program_'s build
            if (!view_) return;
        }
    }
    if (mesh_key_ != scene->cache_key()) {
        view_->set_mesh(scene->cpu_mesh());
        mesh_key_ = scene->cache_key();
    }
    last_ = view_->render(view, target.width(), target.height());
    const maps::Image8 heat = renderer::basis_angle_heat_map(last_, target.width() >= 600 ? 2 : 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int y = 0; y < heat.height; ++y)  // image rows top first, GL rows bottom first
        glTextureSubImage2D(target.color_texture(), 0, 0, heat.height - 1 - y, heat.width, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                            &heat.pixels[heat.index(0, y)]);
    target.bind();
}

}  // namespace relief::viewer
