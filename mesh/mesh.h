// SPDX-License-Identifier: MIT
#pragma once
// Triangle meshes on the CPU. No GL here: the renderer uploads what mesh/ makes.
#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace relief::mesh {

/// One vertex. `tangent.xyz` is the unit tangent (direction of increasing u), `tangent.w` the handedness
/// sign: bitangent = tangent.w * cross(normal, tangent.xyz). This is the MikkTSpace convention, which the
/// renderer's shaders and the baker both use (see mesh/tangents.h).
struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
};
static_assert(sizeof(Vertex) == 48, "Vertex is uploaded as-is; renderer/gpu_mesh.cpp relies on this layout");

/// What displacement moves a vertex by (mesh/displacement.h makes it): one normal per position, and at UV
/// seams one agreed height. Zero-initialised means "the vertex's own normal and the height map".
struct DisplacementVertex {
    glm::vec3 normal{0.0f};    ///< unit displacement normal shared by every vertex at the position; 0: use Vertex::normal
    float seam_weight = 0.0f;  ///< 1 at a UV-seam position: displace by seam_height instead of the height map
    float seam_height = 0.0f;  ///< the height every vertex at that seam position agrees on
    /// Only in a patch mesh (one vertex per triangle corner, TechniqueSceneData::make_patch_mesh): its
    /// triangle's mesh::seam_edge_masks bits as a float, read by the GPU's own subdivision (geometry shader,
    /// tessellation); 0 elsewhere.
    float seam_edges = 0.0f;
};
static_assert(sizeof(DisplacementVertex) == 24, "uploaded as-is by renderer/gpu_mesh.cpp");

struct Mesh {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  ///< triangle list
    /// Empty, or one per vertex (displacement techniques; mesh::displacement_frames). It depends on the
    /// positions and on the height map: subdivision interpolates it (mesh/subdivision.h), other meshes made
    /// from this one drop it.
    std::vector<DisplacementVertex> displacement;
    bool has_normals = false;
    bool has_uvs = false;
    bool has_tangents = false;

    size_t triangle_count() const { return indices.size() / 3; }
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 extent() const { return max - min; }
};
Bounds compute_bounds(const Mesh& mesh);

/// Replaces vertex normals with the area-weighted average of the face normals around each vertex
/// (the seed's section 2: a vertex normal is the average of the normals of its faces). Vertices are not
/// welded, so seams and hard edges keep their split normals.
void compute_vertex_normals(Mesh& mesh);

}  // namespace relief::mesh
