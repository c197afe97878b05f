// SPDX-License-Identifier: MIT
#include "renderer/basic_scene.h"

#include "core/error.h"
#include "renderer/gpu_mesh.h"
#include "renderer/pipeline_state.h"
#include "renderer/render_target.h"

namespace relief::renderer {

BasicShading parse_basic_shading(const std::string& name) {
    if (name == "flat") return BasicShading::Flat;
    if (name == "blinn-phong") return BasicShading::BlinnPhong;
    if (name == "phong") return BasicShading::Phong;
    throw Error("--shading: unknown shading '" + name + "' (valid: flat, blinn-phong, phong)");
}

std::vector<ProgramDesc> basic_scene_programs() {
    return {
        {.label = "scene.flat",
         .vertex = "scene/mesh.vert",
         .fragment = "scene/shaded.frag",
         .defines = {"SHADING_FLAT"}},
        {.label = "scene.smooth", .vertex = "scene/mesh.vert", .fragment = "scene/shaded.frag"},
    };
}

maps::Image8 render_basic_scene(const ShaderLibrary& shaders, const mesh::Mesh& mesh, SceneView view,
                                BasicShading shading, int width, int height) {
    const std::vector<ProgramDesc> programs = basic_scene_programs();
    gl::Program program = shaders.build(programs[shading == BasicShading::Flat ? 0 : 1]);
    view.material.phong_specular = shading == BasicShading::Phong;
    GpuMesh gpu(mesh);
    SceneUniforms uniforms;
    uniforms.upload(make_frame_uniforms(view, width, height), make_object_uniforms(view, false));
    RenderTarget target(width, height, "basic_scene");
    target.bind();
    apply(PipelineState{});
    glClearColor(kBackgroundSrgb, kBackgroundSrgb, kBackgroundSrgb, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    uniforms.bind();
    glUseProgram(program.id());
    gpu.draw();
    glUseProgram(0);
    return target.read_rgba8();
}

}  // namespace relief::renderer
