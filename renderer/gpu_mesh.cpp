// SPDX-License-Identifier: MIT
#include "renderer/gpu_mesh.h"

#include "shaders/common/shared_layout.h"

#include <cstddef>
#include <cstdint>

namespace relief::renderer {

GpuMesh::GpuMesh(const mesh::Mesh& mesh)
    : vertices_(gl::create_buffer(mesh.name + ".vertices")),
      indices_(gl::create_buffer(mesh.name + ".indices")),
      vao_(gl::create_vertex_array(mesh.name)),
      index_count_(GLsizei(mesh.indices.size())) {
    glNamedBufferStorage(vertices_.id(), GLsizeiptr(mesh.vertices.size() * sizeof(mesh::Vertex)), mesh.vertices.data(), 0);
    glNamedBufferStorage(indices_.id(), GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(), 0);
    glVertexArrayVertexBuffer(vao_.id(), 0, vertices_.id(), 0, sizeof(mesh::Vertex));
    glVertexArrayElementBuffer(vao_.id(), indices_.id());
    struct Attr {
        GLuint location;
        GLint size;
        GLuint offset;
    };
    const Attr attrs[] = {{RELIEF_ATTR_POSITION, 3, offsetof(mesh::Vertex, position)},
                          {RELIEF_ATTR_NORMAL, 3, offsetof(mesh::Vertex, normal)},
                          {RELIEF_ATTR_UV, 2, offsetof(mesh::Vertex, uv)},
                          {RELIEF_ATTR_TANGENT, 4, offsetof(mesh::Vertex, tangent)}};
    for (const Attr& a : attrs) {
        glEnableVertexArrayAttrib(vao_.id(), a.location);
        glVertexArrayAttribFormat(vao_.id(), a.location, a.size, GL_FLOAT, GL_FALSE, a.offset);
        glVertexArrayAttribBinding(vao_.id(), a.location, 0);
    }
    if (!mesh.displacement.empty() && mesh.displacement.size() == mesh.vertices.size()) {
        displacement_ = gl::create_buffer(mesh.name + ".displacement");
        glNamedBufferStorage(displacement_.id(), GLsizeiptr(mesh.displacement.size() * sizeof(mesh::DisplacementVertex)),
                             mesh.displacement.data(), 0);
        glVertexArrayVertexBuffer(vao_.id(), 1, displacement_.id(), 0, sizeof(mesh::DisplacementVertex));
        const Attr extra[] = {{RELIEF_ATTR_DISPLACEMENT_NORMAL, 3, offsetof(mesh::DisplacementVertex, normal)},
                              {RELIEF_ATTR_SEAM_HEIGHT, 3, offsetof(mesh::DisplacementVertex, seam_weight)}};
        for (const Attr& a : extra) {
            glEnableVertexArrayAttrib(vao_.id(), a.location);
            glVertexArrayAttribFormat(vao_.id(), a.location, a.size, GL_FLOAT, GL_FALSE, a.offset);
            glVertexArrayAttribBinding(vao_.id(), a.location, 1);
        }
    }
}

void GpuMesh::draw(GLenum mode) const {
    if (!vao_) return;  // no mesh yet (the first model still loading): nothing to draw, not a GL error
    glBindVertexArray(vao_.id());
    glDrawElements(mode, index_count_, GL_UNSIGNED_INT, nullptr);
}

void GpuMesh::draw_range(GLenum mode, GLsizei first, GLsizei count) const {
    if (!vao_) return;
    glBindVertexArray(vao_.id());
    glDrawElements(mode, count, GL_UNSIGNED_INT, reinterpret_cast<const void*>(std::uintptr_t(first) * sizeof(std::uint32_t)));
}

}  // namespace relief::renderer
