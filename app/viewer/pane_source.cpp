// SPDX-License-Identifier: MIT
#include "app/viewer/pane_source.h"

#include "app/viewer/hot_program.h"
#include "core/error.h"
#include "renderer/basic_scene.h"
#include "renderer/pipeline_state.h"

namespace relief::viewer {

void PaneSource::set_parameter(const std::string& key, const std::string&) {
    throw Error("--set: '" + id() + "' has no parameter '" + key + "'");
}

namespace {

class BasicPane final : public PaneSource {
public:
    BasicPane(const renderer::ShaderLibrary& library, std::string id, std::string name, std::string text,
              renderer::ProgramDesc desc)
        : id_(std::move(id)), name_(std::move(name)), text_(std::move(text)), program_(library, std::move(desc)) {}
    std::string id() const override { return id_; }
    std::string name() const override { return name_; }
    std::string explanation() const override { return text_; }
    void draw(const PaneDrawContext& c) override {
        if (!program_.ok()) return;
        renderer::apply(renderer::PipelineState{});
        glUseProgram(program_.id());
        c.gpu_mesh.draw();
        glUseProgram(0);
    }
    std::string error() const override { return program_.error(); }
    void reload_changed_shaders() override { program_.reload_if_changed(); }

private:
    std::string id_, name_, text_;
    HotProgram program_;
};

}  // namespace

std::vector<std::unique_ptr<PaneSource>> make_basic_pane_sources(const renderer::ShaderLibrary& library) {
    const std::vector<renderer::ProgramDesc> programs = renderer::basic_scene_programs();
    std::vector<std::unique_ptr<PaneSource>> out;
    out.push_back(std::make_unique<BasicPane>(
        library, "basic.flat", "Flat shading",
        "One normal per triangle, from the screen-space derivatives of the position: every facet shows. "
        "No maps are used; this is the mesh as the GPU sees it.",
        programs[0]));
    out.push_back(std::make_unique<BasicPane>(
        library, "basic.blinn-phong", "Smooth shading (Blinn-Phong)",
        "Vertex normals interpolated across each triangle and lit with the Blinn-Phong model (half vector). "
        "No maps: the baseline every surface-detail technique starts from.",
        programs[1]));
    return out;
}

}  // namespace relief::viewer
