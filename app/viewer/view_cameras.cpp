// SPDX-License-Identifier: MIT
#include "app/viewer/view_cameras.h"

#include <algorithm>
#include <cmath>

namespace relief::viewer {

void ViewCameras::set_mesh(const mesh::Mesh& mesh) {
    points_.clear();
    points_.reserve(mesh.vertices.size());
    for (const mesh::Vertex& v : mesh.vertices) points_.push_back(v.position);
    scene_radius_ = bounding_radius(points_);
    orbit = OrbitCamera{};
    pending_fit_ = Fit::ThisAngle;
}

void ViewCameras::fit(Fit which, CameraMode mode) {
    if (points_.empty()) return;                     // the first model is still loading
    if (which == Fit::ThisAngle && initial_view_) {  // --view: its angles, and its distance if given
        orbit.yaw_degrees = initial_view_->yaw_degrees;
        orbit.pitch_degrees = initial_view_->pitch_degrees;
        fit_any_angle(orbit, points_, pane_aspect_);
        if (initial_view_->distance) orbit.distance = *initial_view_->distance;
        initial_view_.reset();
    } else if (which == Fit::ThisAngle && mode == CameraMode::Arcball) {
        orbit = orbit_from_arcball(arcball);  // keep the arcball's direction (its roll is fitted away)
        fit_any_angle(orbit, points_, pane_aspect_);
    } else if (which == Fit::FromAbove) {
        fit_from_above(orbit, points_, pane_aspect_);
    } else if (which == Fit::Front) {
        fit_front(orbit, points_, pane_aspect_);
    } else {
        fit_any_angle(orbit, points_, pane_aspect_);
    }
    fly = fly_from_orbit(orbit);
    arcball = arcball_from_orbit(orbit);
}

void ViewCameras::update(float pane_aspect, CameraMode mode) {
    pane_aspect_ = pane_aspect;
    if (!pending_fit_ || points_.empty()) return;
    const Fit which = *pending_fit_;
    pending_fit_.reset();
    fit(which, mode);
}

void ViewCameras::handle_input(const FrameInput& in, Rect scene_area, CameraMode mode, bool keys, bool mouse) {
    if (keys && mode == CameraMode::Fly) {
        glm::vec3 move(0.0f);
        if (in.down(Key::W)) move.z += 1.0f;
        if (in.down(Key::S)) move.z -= 1.0f;
        if (in.down(Key::D)) move.x += 1.0f;
        if (in.down(Key::A)) move.x -= 1.0f;
        if (in.down(Key::E)) move.y += 1.0f;
        if (in.down(Key::Q)) move.y -= 1.0f;
        const float speed = scene_radius_ * (in.down(Key::Shift) ? 3.0f : 1.0f);
        fly.move(move, speed, float(in.dt_seconds));
    }
    if (!mouse || !scene_area.contains(in.mouse.x, in.mouse.y)) return;
    const bool pan = in.mouse_middle || (in.mouse_left && in.down(Key::Shift));
    if (mode == CameraMode::Orbit) {
        if (pan) orbit.pan(in.mouse_delta.x, in.mouse_delta.y, float(scene_area.height));
        else if (in.mouse_left) orbit.rotate(in.mouse_delta.x, in.mouse_delta.y);
        if (in.wheel != 0.0f) orbit.zoom(in.wheel);
    } else if (mode == CameraMode::Arcball) {
        // The virtual sphere fills the scene area's shorter side, centred on it.
        const glm::vec2 centre(float(scene_area.x) + 0.5f * float(scene_area.width),
                               float(scene_area.y) + 0.5f * float(scene_area.height));
        const float radius = 0.5f * float(std::min(scene_area.width, scene_area.height));
        if (pan) arcball.pan(in.mouse_delta.x, in.mouse_delta.y, float(scene_area.height));
        else if (in.mouse_left) arcball.drag(in.mouse - in.mouse_delta, in.mouse, centre, radius);
        if (in.wheel != 0.0f) arcball.zoom(in.wheel);
    } else {
        if (in.mouse_right || in.mouse_left) fly.look(in.mouse_delta.x, in.mouse_delta.y);
        if (in.wheel != 0.0f) fly.fov_y_degrees = std::clamp(fly.fov_y_degrees - 2.0f * in.wheel, 10.0f, 100.0f);
    }
}

renderer::Camera ViewCameras::camera(CameraMode mode, bool orthographic) const {
    renderer::Camera c;
    switch (mode) {
        case CameraMode::Orbit: c = orbit.camera(scene_radius_); break;
        case CameraMode::Arcball: c = arcball.camera(scene_radius_); break;
        case CameraMode::Fly: c = fly.camera(scene_radius_); break;
    }
    if (orthographic) {
        // Orbit and arcball keep the view size at their target; free fly shows the scene's diameter.
        const float d = mode == CameraMode::Orbit     ? orbit.distance
                        : mode == CameraMode::Arcball ? arcball.distance
                                                      : scene_radius_ / std::tan(glm::radians(c.fov_y_degrees) * 0.5f);
        make_orthographic(c, d);
    }
    return c;
}

std::string ViewCameras::view_flags(const ViewerSettings& s) const {
    if (s.camera_mode == CameraMode::Fly) return "";
    const OrbitCamera o = s.camera_mode == CameraMode::Orbit ? orbit : orbit_from_arcball(arcball);
    return view_flags_text(o, s.orthographic, s.light.azimuth_degrees, s.light.elevation_degrees);
}

void apply_light_settings(const LightSettings& s, float scene_radius, renderer::Light& light) {
    const glm::vec3 dir = light_direction(s.azimuth_degrees, s.elevation_degrees);
    light.direction = dir;
    light.is_point = s.point_light;
    light.position = dir * s.point_distance * scene_radius;
    light.color = s.color;
    light.intensity = s.intensity;
}

void animate_light(LightSettings& s, double dt) {
    if (!s.animate) return;
    s.azimuth_degrees =
        std::fmod(s.azimuth_degrees + float(dt) * s.animation_degrees_per_second + 540.0f, 360.0f) - 180.0f;
}

}  // namespace relief::viewer
