// SPDX-License-Identifier: MIT
#pragma once
// A pass's whole fixed-function state as one value, applied with one call at draw time, so no draw
// depends on state another left behind.
#include "renderer/gl/gl.h"

namespace relief::renderer {

struct PipelineState {
    bool depth_test = true;
    bool depth_write = true;
    bool cull_back_faces = true;
    bool blend = false;          ///< premultiplied-alpha-free "over" blending when true
    bool wireframe = false;
    int patch_vertices = 0;      ///< > 0 sets GL_PATCH_VERTICES (tessellation)
};

inline void apply(const PipelineState& s) {
    if (s.depth_test) glEnable(GL_DEPTH_TEST); else glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
    if (s.cull_back_faces) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    if (s.blend) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    glPolygonMode(GL_FRONT_AND_BACK, s.wireframe ? GL_LINE : GL_FILL);
    if (s.patch_vertices > 0) glPatchParameteri(GL_PATCH_VERTICES, s.patch_vertices);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);  // sRGB encoding happens in the shaders (common/color.glsl)
}

}  // namespace relief::renderer
