// SPDX-License-Identifier: MIT
#pragma once
// The viewer's two cameras (the seed's Height Maker, section 4): an orbit camera turning around a look-at
// point (left drag turns, middle or shift+left drag pans, wheel zooms) and a free-fly camera (WASD + QE
// move, right drag looks). Both produce a renderer::Camera. The three fits frame a mesh's vertices exactly:
// from above, from the front, or along the current view direction (FitModelFromAbove / FitModelFront /
// FitModelAnyAngle). Pure math: no GL, no window; tests/viewer/test_viewer_cpu.cpp checks them.
#include "renderer/scene.h"

#include <glm/glm.hpp>

#include <span>

namespace relief::viewer {

struct OrbitCamera {
    glm::vec3 target{0.0f};
    float yaw_degrees = 0.0f;     ///< around +Y; 0 looks along -Z (camera on the +Z side)
    float pitch_degrees = -20.0f; ///< negative looks down; clamped to (-89.9, 89.9)
    float distance = 3.2f;        ///< from target to eye, world units
    float fov_y_degrees = 40.0f;

    glm::vec3 forward() const;    ///< unit view direction (eye → target)
    glm::vec3 eye() const { return target - forward() * distance; }
    renderer::Camera camera(float scene_radius) const;

    void rotate(float dx_pixels, float dy_pixels);        ///< 0.3 degrees per pixel
    void pan(float dx_pixels, float dy_pixels, float viewport_height);
    void zoom(float wheel_steps);                         ///< each step scales the distance by 0.9 or 1/0.9
};

struct FlyCamera {
    glm::vec3 position{0.0f, 0.6f, 3.2f};
    float yaw_degrees = 0.0f;
    float pitch_degrees = -10.0f;
    float fov_y_degrees = 40.0f;

    glm::vec3 forward() const;
    renderer::Camera camera(float scene_radius) const;
    void look(float dx_pixels, float dy_pixels);
    /// Moves by `local` (x right, y up, z forward) times `speed` (world units per second) times dt.
    void move(glm::vec3 local, float speed, float dt_seconds);
};

/// Radius of the bounding sphere of `points` around their box centre (>= 1e-3).
float bounding_radius(std::span<const glm::vec3> points);

/// Frames every point: keeps `camera`'s direction (yaw/pitch) and field of view, puts the target at the
/// box centre and picks the smallest distance at which every point lies inside the frustum with 1% padding
/// and in front of the near plane. `aspect` = width / height of the viewport.
void fit_any_angle(OrbitCamera& camera, std::span<const glm::vec3> points, float aspect);
/// Looks straight down (-Y) at the model, centred in x and z, then fits as fit_any_angle.
void fit_from_above(OrbitCamera& camera, std::span<const glm::vec3> points, float aspect);
/// Looks along -Z at the model's front (+Z side), then fits as fit_any_angle: no vertex is behind the camera.
void fit_front(OrbitCamera& camera, std::span<const glm::vec3> points, float aspect);

/// The fly camera placed where the orbit camera's eye is, looking the same way.
FlyCamera fly_from_orbit(const OrbitCamera& orbit);

}  // namespace relief::viewer
