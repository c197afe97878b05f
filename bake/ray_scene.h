// SPDX-License-Identifier: MIT
#pragma once
// A triangle mesh in an Embree 3 BVH, for the bakers' ray queries. Each RayScene owns its own Embree device
// (nothing global). Queries are thread-safe; the mesh must outlive the scene (its vertex and index
// buffers are shared with Embree, not copied).
#include "mesh/mesh.h"

#include <embree3/rtcore.h>

namespace relief::bake {

struct RayHit {
    bool hit = false;
    float t = 0.0f;            ///< distance along the (unit) direction
    std::uint32_t triangle = 0;
    glm::vec3 barycentric{0};  ///< weights of the triangle's corners 0, 1, 2
};

/// One ray of a batch: origin + t*direction for t in [t_near, t_far]; `direction` must be unit length.
struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0, 0, 1};
    float t_near = 0.0f;
    float t_far = 0.0f;
};

struct RaySceneOptions {
    /// Watertight traversal: a ray through a shared edge or vertex surely hits one of its triangles.
    bool robust = true;
    /// Embree's LOW build quality (Morton): builds several times faster, traces a little slower. For one
    /// bake of a big high-poly the build dominates, so the bakers use it.
    bool fast_build = true;
};

class RayScene {
public:
    /// Builds the BVH. Throws relief::Error if Embree fails.
    explicit RayScene(const mesh::Mesh& mesh, const RaySceneOptions& options = {});
    ~RayScene();
    RayScene(const RayScene&) = delete;
    RayScene& operator=(const RayScene&) = delete;

    /// Nearest hit along origin + t*direction for t in [t_near, t_far]; `direction` must be unit length.
    RayHit intersect(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far) const;
    /// The first hit of each ray. Rays are traced in packets of 16 with Embree's coherent-ray flag: for
    /// neighbouring rays (a baker's texels) that is about twice the rate of intersect() on this machine's
    /// AVX-512 CPU (docs/BENCHMARKS.md, "Baking"). Any `count`; `hits` gets `count` entries.
    void intersect_first(const Ray* rays, RayHit* hits, size_t count) const;
    /// For each ray the hit nearest to its pivot point origin + pivots[i]*direction, searched over the whole
    /// [t_near, t_far] in one traversal (an intersection filter keeps the nearest and lets the ray go on
    /// only while a nearer hit is still possible). A two-sided "nearest surface" query for the price of
    /// about one ray. Same packets as intersect_first.
    void intersect_nearest_to_pivot(const Ray* rays, const float* pivots, RayHit* hits, size_t count) const;
    /// True if anything is hit within [t_near, t_far].
    bool occluded(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far) const;

    /// Interpolated unit vertex normal at a hit.
    glm::vec3 normal_at(const RayHit& hit) const;
    glm::vec3 position_at(const RayHit& hit) const;

    const mesh::Mesh& mesh() const { return *mesh_; }
    double build_seconds() const { return build_seconds_; }

private:
    const mesh::Mesh* mesh_;
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    double build_seconds_ = 0.0;
};

}  // namespace relief::bake
