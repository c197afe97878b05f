// SPDX-License-Identifier: MIT
#include "bake/ray_scene.h"

#include "core/error.h"
#include "mesh/mesh_io.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace relief::bake {

namespace {
std::string embree_error(RTCDevice device) {
    switch (rtcGetDeviceError(device)) {
        case RTC_ERROR_NONE: return "no error";
        case RTC_ERROR_OUT_OF_MEMORY: return "Embree: out of memory";
        case RTC_ERROR_INVALID_ARGUMENT: return "Embree: invalid argument";
        case RTC_ERROR_INVALID_OPERATION: return "Embree: invalid operation";
        case RTC_ERROR_UNSUPPORTED_CPU: return "Embree: unsupported CPU";
        default: return "Embree: unknown error";
    }
}
}  // namespace

RayScene::RayScene(const mesh::Mesh& mesh, const RaySceneOptions& options) : mesh_(&mesh) {
    const auto start = std::chrono::steady_clock::now();
    // Embree's builder asserts (aborts the process) on coordinates it cannot bound; loaded meshes are
    // checked at load (mesh::load_mesh names the file), this catches meshes made in code.
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec3 p = mesh.vertices[i].position;
        if (!(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) <= mesh::kMaxCoordinate))
            throw Error("mesh: vertex " + std::to_string(i) + " lies beyond the +-1e18 that Embree can trace (or is not finite)");
    }
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw Error("Embree: cannot create a device");
    scene_ = rtcNewScene(device_);
    // The context filter flag lets intersect_nearest_to_pivot install its filter per query (other queries
    // pass none and are not slowed measurably).
    rtcSetSceneFlags(scene_, RTCSceneFlags((options.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE) |
                                           RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
    rtcSetSceneBuildQuality(scene_, options.fast_build ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_MEDIUM);
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geom, options.fast_build ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_MEDIUM);
    // Shared buffers: positions sit at offset 0 of the 48-byte mesh::Vertex, and Embree's 16-byte reads of
    // the last position stay inside that vertex.
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, mesh.vertices.data(), 0,
                               sizeof(mesh::Vertex), mesh.vertices.size());
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.indices.data(), 0,
                               3 * sizeof(std::uint32_t), mesh.triangle_count());
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) {
        const std::string e = embree_error(device_);
        rtcReleaseScene(scene_);
        rtcReleaseDevice(device_);
        throw Error(e);
    }
    build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

RayScene::~RayScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
}

RayHit RayScene::intersect(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    rh.ray.org_x = origin.x;
    rh.ray.org_y = origin.y;
    rh.ray.org_z = origin.z;
    rh.ray.dir_x = direction.x;
    rh.ray.dir_y = direction.y;
    rh.ray.dir_z = direction.z;
    rh.ray.tnear = t_near;
    rh.ray.tfar = t_far;
    rh.ray.time = 0.0f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    RayHit out;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
    out.hit = true;
    out.t = rh.ray.tfar;
    out.triangle = rh.hit.primID;
    out.barycentric = glm::vec3(1.0f - rh.hit.u - rh.hit.v, rh.hit.u, rh.hit.v);
    return out;
}

namespace {

constexpr int kPacket = 16;

/// The intersect context of a batch: Embree hands it back to the filter, which finds the packet's pivots
/// and best hits through it (the context must come first).
struct PivotContext {
    RTCIntersectContext context;
    const float* pivot = nullptr;  ///< per lane
    float* best_distance = nullptr;
    RayHit* best = nullptr;
};

/// Keeps the hit nearest to the pivot. A hit beyond the pivot is accepted (Embree then shortens the ray to
/// it: anything further is further from the pivot too); a hit before the pivot is recorded but rejected,
/// so the traversal goes on to look for a nearer one on the far side.
void keep_nearest_to_pivot(const RTCFilterFunctionNArguments* args) {
    const PivotContext* c = reinterpret_cast<const PivotContext*>(args->context);
    for (unsigned k = 0; k < args->N; ++k) {
        if (args->valid[k] != -1) continue;
        const unsigned lane = RTCRayN_id(args->ray, args->N, k);
        const float t = RTCRayN_tfar(args->ray, args->N, k);  // the candidate's distance
        const float d = std::abs(t - c->pivot[lane]);
        if (d < c->best_distance[lane]) {
            c->best_distance[lane] = d;
            RayHit& b = c->best[lane];
            b.hit = true;
            b.t = t;
            b.triangle = RTCHitN_primID(args->hit, args->N, k);
            const float u = RTCHitN_u(args->hit, args->N, k), v = RTCHitN_v(args->hit, args->N, k);
            b.barycentric = glm::vec3(1.0f - u - v, u, v);
        }
        if (t < c->pivot[lane]) args->valid[k] = 0;
    }
}

/// Traces rays[0..count) in packets of 16; with `pivots`, through keep_nearest_to_pivot.
void trace_packets(RTCScene scene, const Ray* rays, const float* pivots, RayHit* hits, size_t count) {
    for (size_t first = 0; first < count; first += kPacket) {
        const int lanes = int(std::min<size_t>(kPacket, count - first));
        alignas(64) int valid[kPacket];
        alignas(64) RTCRayHit16 rh;
        float pivot[kPacket], best_distance[kPacket];
        for (int k = 0; k < kPacket; ++k) {
            valid[k] = k < lanes ? -1 : 0;
            const Ray& r = rays[first + size_t(std::min(k, lanes - 1))];
            rh.ray.org_x[k] = r.origin.x;
            rh.ray.org_y[k] = r.origin.y;
            rh.ray.org_z[k] = r.origin.z;
            rh.ray.dir_x[k] = r.direction.x;
            rh.ray.dir_y[k] = r.direction.y;
            rh.ray.dir_z[k] = r.direction.z;
            rh.ray.tnear[k] = r.t_near;
            rh.ray.tfar[k] = r.t_far;
            rh.ray.time[k] = 0.0f;
            rh.ray.mask[k] = 0xFFFFFFFFu;
            rh.ray.id[k] = unsigned(k);
            rh.ray.flags[k] = 0;
            rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
            pivot[k] = pivots ? pivots[first + size_t(std::min(k, lanes - 1))] : 0.0f;
            best_distance[k] = std::numeric_limits<float>::infinity();
        }
        RayHit* out = hits + first;
        PivotContext c;
        rtcInitIntersectContext(&c.context);
        c.context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        if (pivots) {
            RayHit best[kPacket];
            c.context.filter = keep_nearest_to_pivot;
            c.pivot = pivot;
            c.best_distance = best_distance;
            c.best = best;
            rtcIntersect16(valid, scene, &c.context, &rh);
            for (int k = 0; k < lanes; ++k) out[k] = best[k];
        } else {
            rtcIntersect16(valid, scene, &c.context, &rh);
            for (int k = 0; k < lanes; ++k) {
                RayHit& h = out[k];
                h = RayHit{};
                if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
                h.hit = true;
                h.t = rh.ray.tfar[k];
                h.triangle = rh.hit.primID[k];
                h.barycentric = glm::vec3(1.0f - rh.hit.u[k] - rh.hit.v[k], rh.hit.u[k], rh.hit.v[k]);
            }
        }
    }
}

}  // namespace

void RayScene::intersect_first(const Ray* rays, RayHit* hits, size_t count) const {
    trace_packets(scene_, rays, nullptr, hits, count);
}

void RayScene::intersect_nearest_to_pivot(const Ray* rays, const float* pivots, RayHit* hits, size_t count) const {
    trace_packets(scene_, rays, pivots, hits, count);
}

bool RayScene::occluded(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray;
    ray.org_x = origin.x;
    ray.org_y = origin.y;
    ray.org_z = origin.z;
    ray.dir_x = direction.x;
    ray.dir_y = direction.y;
    ray.dir_z = direction.z;
    ray.tnear = t_near;
    ray.tfar = t_far;
    ray.time = 0.0f;
    ray.mask = 0xFFFFFFFFu;
    ray.id = 0;
    ray.flags = 0;
    rtcOccluded1(scene_, &context, &ray);
    return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

glm::vec3 RayScene::normal_at(const RayHit& hit) const {
    const std::uint32_t* idx = &mesh_->indices[size_t(hit.triangle) * 3];
    const glm::vec3 n = hit.barycentric.x * mesh_->vertices[idx[0]].normal +
                        hit.barycentric.y * mesh_->vertices[idx[1]].normal +
                        hit.barycentric.z * mesh_->vertices[idx[2]].normal;
    const float len = glm::length(n);
    return len > 0.0f ? n / len : glm::vec3(0, 0, 1);
}

glm::vec3 RayScene::position_at(const RayHit& hit) const {
    const std::uint32_t* idx = &mesh_->indices[size_t(hit.triangle) * 3];
    return hit.barycentric.x * mesh_->vertices[idx[0]].position + hit.barycentric.y * mesh_->vertices[idx[1]].position +
           hit.barycentric.z * mesh_->vertices[idx[2]].position;
}

}  // namespace relief::bake
