// SPDX-License-Identifier: MIT
#include "bake/ray_scene.h"

#include "core/error.h"

#include <chrono>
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
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw Error("Embree: cannot create a device");
    scene_ = rtcNewScene(device_);
    if (options.robust) rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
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
