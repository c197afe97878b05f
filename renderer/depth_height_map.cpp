// SPDX-License-Identifier: MIT
#include "renderer/depth_height_map.h"

#include "renderer/gpu_mesh.h"
#include "renderer/pipeline_state.h"
#include "renderer/render_target.h"

#include <glm/gtc/type_ptr.hpp>

namespace relief::renderer {

std::vector<ProgramDesc> depth_height_programs() {
    return {{.label = "bake.depth_height", .vertex = "bake/depth_height.vert", .fragment = "bake/depth_height.frag"}};
}

bake::HeightMap render_depth_height_map(const ShaderLibrary& shaders, const mesh::Mesh& mesh, const bake::HeightView& view) {
    gl::Program program = shaders.build(depth_height_programs()[0]);
    const GpuMesh gpu(mesh);
    const int n = view.resolution;
    RenderTarget target(n, n, "depth_height");
    // Widen the clip range a little so the extreme points are not clipped; the formula uses the bounds.
    const float margin = 1e-3f * std::max(view.far_depth - view.near_depth, 1e-6f);
    const glm::mat4 view_projection = view.projection_matrix(margin) * view.view_matrix();
    target.bind();
    PipelineState state;
    state.cull_back_faces = false;  // the seed's depth map sees whatever is nearest, front or back face
    apply(state);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(program.id());
    glProgramUniformMatrix4fv(program.id(), 0, 1, GL_FALSE, glm::value_ptr(view_projection));
    glProgramUniform4f(program.id(), 1, view.near_depth - margin, view.far_depth + margin, view.near_depth, view.far_depth);
    gpu.draw();
    glUseProgram(0);
    glBindVertexArray(0);
    const maps::Image8 rgba = target.read_rgba8();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    bake::HeightMap out{maps::ImageF(n, n, 1, 0.0f), maps::Image8(n, n, 1, 0)};
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            if (rgba.at(x, y, 3) == 0) continue;
            const unsigned level = unsigned(rgba.at(x, y, 0)) * 256u + rgba.at(x, y, 1);
            out.height.at(x, y) = float(level) / 65535.0f;
            out.hit.at(x, y) = 255;
        }
    return out;
}

}  // namespace relief::renderer
