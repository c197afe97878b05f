// SPDX-License-Identifier: MIT
#pragma once
// One pane kind per technique in the registry (renderer/techniques/registry.h): the viewer builds each
// technique once, draws it through draw_pane() of renderer/comparison.h, and rebuilds it when one of its
// shader files changes (hot reload). A failed rebuild keeps the last good technique and holds the error
// (mapped to shaders/file:line by the shader loader) for the screen.
#include "renderer/shader_loader.h"
#include "renderer/technique.h"
#include "renderer/technique_scene.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace relief::viewer {

class TechniquePane {
public:
    /// Unbuilt: the programs compile on the first ensure_built() (only shown panes pay for it).
    TechniquePane(const renderer::ShaderLibrary& library, const renderer::TechniqueInfo& info);

    /// Builds once; returns ready().
    bool ensure_built();
    /// ensure_built() has been called (ready() or not).
    bool built() const { return built_; }
    const renderer::TechniqueInfo& info() const { return info_; }
    const std::string& id() const { return info_.id; }
    bool ready() const { return bool(technique_); }
    const std::string& error() const { return error_; }
    /// Why the last draw was refused (renderer::PaneOverBudget), else empty.
    const std::string& budget_error() const { return budget_error_; }
    /// The budget refusal once, when it first appears or changes (for the viewer's messages).
    std::optional<std::string> take_new_budget_error() {
        if (budget_error_ == reported_budget_error_) return std::nullopt;
        reported_budget_error_ = budget_error_;
        return budget_error_.empty() ? std::nullopt : std::optional<std::string>(budget_error_);
    }

    /// Clears the bound framebuffer (alpha 0 = uncovered) and draws. No-op without a built technique.
    renderer::DrawStats draw(const renderer::TechniqueScene& scene, const ParamValues& values, int width, int height);
    /// Draws the technique's own triangles as lines of `color` (sRGB) over the bound framebuffer, after draw():
    /// the generated geometry (renderer::DrawInputs::wire_color). No-op without a built technique or over budget.
    void draw_wireframe(const renderer::TechniqueScene& scene, const ParamValues& values, int width, int height,
                        glm::vec3 color);
    /// The fetch-count debug view (renderer/fetch_view.h) of a parallax-family technique: its program counting
    /// its height reads, built on first use; anything else (or a failed build) draws as draw() does.
    renderer::DrawStats draw_fetch_view(const renderer::TechniqueScene& scene, const ParamValues& values, int width,
                                        int height);
    /// The technique's Technique::prepared_mesh_key (nullopt before it is built or when it draws the scene's mesh).
    std::optional<std::string> prepared_mesh_key(const renderer::TechniqueScene& scene, const ParamValues& values) const {
        return technique_ ? technique_->prepared_mesh_key(scene.data(), values) : std::nullopt;
    }

    /// Technique::triangles_estimate of `values` in `scene` where it is known without making a mesh on this
    /// thread (the technique draws the scene's mesh, its mesh is prepared, or its last draw was of these values);
    /// else 0.
    std::uint64_t triangles_estimate(const renderer::TechniqueScene& scene, const ParamValues& values) const;

    /// Rebuilds if a shader file changed. Returns true if it tried; error() tells how it went.
    bool reload_if_changed();
    void rebuild();

private:
    void record_files();
    const renderer::ShaderLibrary& library_;
    bool built_ = false;
    renderer::TechniqueInfo info_;
    std::unique_ptr<renderer::Technique> technique_;
    std::unique_ptr<renderer::Technique> fetch_view_;  ///< made by the first draw_fetch_view, dropped by rebuild()
    std::string error_;
    std::string budget_error_, reported_budget_error_;  ///< renderer::PaneOverBudget of the last draw
    std::optional<std::string> last_drawn_mesh_key_;    ///< prepared_mesh_key of the last draw that drew
    std::vector<std::string> files_;
    std::vector<std::filesystem::file_time_type> stamps_;
};

/// The technique pane of `id`, or null.
TechniquePane* find_technique(const std::vector<std::unique_ptr<TechniquePane>>& techniques, const std::string& id);
/// The ground truth's technique pane, or null.
TechniquePane* find_truth(const std::vector<std::unique_ptr<TechniquePane>>& techniques);

}  // namespace relief::viewer
