// SPDX-License-Identifier: MIT
#include "renderer/basis_angle.h"

#include "mesh/tangents.h"
#include "renderer/pane_compose.h"
#include "renderer/pane_metrics.h"
#include "renderer/pipeline_state.h"
#include "renderer/text_overlay.h"
#include "shaders/common/shared_layout.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>

namespace relief::renderer {

namespace {

// One vertex per triangle corner: the corner's own frame and the per-triangle frame of its triangle.
struct CornerVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec4 tangent_a;
    glm::vec4 tangent_b;
};

}  // namespace

ProgramDesc BasisAngleView::program() {
    return {.label = "diagnostics.basis_angle",
            .vertex = "diagnostics/basis_angle.vert",
            .fragment = "diagnostics/basis_angle.frag"};
}

BasisAngleView::BasisAngleView(const ShaderLibrary& shaders) : program_(shaders.build(program())) {}

void BasisAngleView::set_mesh(const mesh::Mesh& m) {
    // with_per_triangle_tangents keeps the triangle order and writes corner k of triangle t as vertex 3t + k.
    const mesh::Mesh per_triangle = mesh::with_per_triangle_tangents(m);
    std::vector<CornerVertex> corners(m.indices.size());
    for (std::size_t i = 0; i < m.indices.size(); ++i) {
        const mesh::Vertex& v = m.vertices[m.indices[i]];
        corners[i] = {v.position, v.normal, v.tangent, per_triangle.vertices[i].tangent};
    }
    vertices_ = gl::create_buffer("basis_angle.vertices");
    vao_ = gl::create_vertex_array("basis_angle");
    glNamedBufferStorage(vertices_.id(), GLsizeiptr(corners.size() * sizeof(CornerVertex)), corners.data(), 0);
    glVertexArrayVertexBuffer(vao_.id(), 0, vertices_.id(), 0, sizeof(CornerVertex));
    const struct {
        GLuint location;
        GLint size;
        GLuint offset;
    } attrs[] = {{RELIEF_ATTR_POSITION, 3, offsetof(CornerVertex, position)},
                 {RELIEF_ATTR_NORMAL, 3, offsetof(CornerVertex, normal)},
                 {RELIEF_ATTR_TANGENT, 4, offsetof(CornerVertex, tangent_a)},
                 {4, 4, offsetof(CornerVertex, tangent_b)}};
    for (const auto& a : attrs) {
        glEnableVertexArrayAttrib(vao_.id(), a.location);
        glVertexArrayAttribFormat(vao_.id(), a.location, a.size, GL_FLOAT, GL_FALSE, a.offset);
        glVertexArrayAttribBinding(vao_.id(), a.location, 0);
    }
    vertex_count_ = GLsizei(corners.size());
}

BasisAngleImage BasisAngleView::render(const SceneView& view, int width, int height) {
    if (!target_ || target_->width() != width || target_->height() != height)
        target_.emplace(width, height, "basis_angle", true);
    target_->bind();
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearNamedFramebufferfv(target_->framebuffer(), GL_COLOR, 0, zero);
    glClearNamedFramebufferfv(target_->framebuffer(), GL_COLOR, 1, zero);
    glClear(GL_DEPTH_BUFFER_BIT);
    uniforms_.upload(make_frame_uniforms(view, width, height), make_object_uniforms(view, false));
    uniforms_.bind();
    apply(PipelineState{});
    glUseProgram(program_.id());
    if (vao_) {
        glBindVertexArray(vao_.id());
        glDrawArrays(GL_TRIANGLES, 0, vertex_count_);
    }
    glUseProgram(0);
    const maps::ImageF angles = target_->read_surface_uv();  // (degrees, 1) where drawn
    BasisAngleImage out;
    out.degrees = maps::ImageF(width, height, 1, 0.0f);
    out.covered = maps::Image8(width, height, 1, 0);
    double sum = 0.0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (angles.at(x, y, 1) < 0.5f) continue;
            const float d = angles.at(x, y, 0);
            out.degrees.at(x, y) = d;
            out.covered.at(x, y) = 255;
            sum += d;
            out.max_degrees = std::max(out.max_degrees, double(d));
            ++out.covered_pixels;
        }
    out.mean_degrees = out.covered_pixels ? sum / double(out.covered_pixels) : 0.0;
    return out;
}

std::string basis_angle_summary(const BasisAngleImage& image) {
    char text[160];
    std::snprintf(text, sizeof text, "mean %.2f deg, max %.2f deg over %zu pixels", image.mean_degrees,
                  image.max_degrees, image.covered_pixels);
    return text;
}

maps::Image8 basis_angle_heat_map(const BasisAngleImage& image, int scale) {
    const int w = image.degrees.width, h = image.degrees.height;
    const std::uint8_t bg = std::uint8_t(std::lround(kBackgroundSrgb * 255.0f));
    maps::Image8 out(w, h, 4, 0, maps::ColorSpace::Srgb);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool covered = image.covered.at(x, y) != 0;
            const std::array<std::uint8_t, 3> c =
                covered ? heat_colour(std::min(1.0, double(image.degrees.at(x, y)) / kBasisAngleFullScaleDegrees))
                        : std::array<std::uint8_t, 3>{bg, bg, bg};
            for (int k = 0; k < 3; ++k) out.at(x, y, k) = c[size_t(k)];
            out.at(x, y, 3) = 255;  // opaque: the legend and text blend over the background too
        }
    draw_heat_legend(out, w - 4, h - 4, scale,
                     {.title = "basis angle, degrees", .full_scale = kBasisAngleFullScaleDegrees, .unit = ""});
    char summary[96];
    std::snprintf(summary, sizeof summary, "Mikk vs per-triangle: mean %.2f max %.2f deg", image.mean_degrees,
                  image.max_degrees);
    const auto [tw, th] = measure_text(summary, scale);
    fill_rect(out, 2, 2, tw + 6, th + 6, {0, 0, 0, 200});
    draw_text(out, 5, 5, summary, {235, 235, 235, 255}, scale);
    return out;
}

}  // namespace relief::renderer
