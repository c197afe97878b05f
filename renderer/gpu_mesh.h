// SPDX-License-Identifier: MIT
#pragma once
// A mesh uploaded to GL: interleaved mesh::Vertex buffer, index buffer, the mesh's displacement data
// (mesh::DisplacementVertex) in a second buffer when it has any, and a VAO whose attribute locations come
// from shaders/common/shared_layout.h. Without displacement data those attributes read GL's default (0,0,0,1):
// "own normal, height map".
#include "mesh/mesh.h"
#include "renderer/gl/objects.h"

namespace relief::renderer {

class GpuMesh {
public:
    GpuMesh() = default;
    explicit GpuMesh(const mesh::Mesh& mesh);

    /// Draws all triangles with `mode` (GL_TRIANGLES, or GL_PATCHES with patch size 3 for tessellation).
    /// Binds its VAO; leaves it bound.
    void draw(GLenum mode = GL_TRIANGLES) const;
    /// Draws `count` indices from index `first` (a range of whole triangles or patches). Binds its VAO.
    void draw_range(GLenum mode, GLsizei first, GLsizei count) const;
    GLsizei index_count() const { return index_count_; }
    size_t triangle_count() const { return size_t(index_count_) / 3; }
    explicit operator bool() const { return bool(vao_); }

private:
    gl::Buffer vertices_, indices_, displacement_;
    gl::VertexArray vao_;
    GLsizei index_count_ = 0;
};

}  // namespace relief::renderer
