// SPDX-License-Identifier: MIT
#pragma once
// The viewer's cameras (the seed's Height Maker, section 4): an orbit (turntable) camera turning around a
// look-at point by yaw and pitch (left drag turns, middle or shift+left drag pans, wheel zooms), a true
// arcball (Shoemake 1992: the rotation from two points on a virtual sphere, so it can roll and a closed drag
// returns where it began) and a free-fly camera (WASD + QE move, right drag looks). All produce a
// renderer::Camera, perspective or orthographic. `--view YAW,PITCH,DISTANCE` and `--light AZIMUTH,ELEVATION`
// (relief render / view) mean the same numbers as the orbit camera and the viewer's light. The three fits frame a mesh's vertices exactly:
// from above, from the front, or along the current view direction (FitModelFromAbove / FitModelFront /
// FitModelAnyAngle). Pure math: no GL, no window; tests/viewer/test_viewer_cpu.cpp checks them.
#include "renderer/scene.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <span>
#include <string>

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

/// Shoemake's arcball. `orientation` is the camera-to-world rotation (the camera looks along
/// orientation * -Z, its up is orientation * +Y); the eye sits `distance` from `target` behind it.
struct ArcballCamera {
    glm::vec3 target{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
    float distance = 3.2f;
    float fov_y_degrees = 40.0f;

    glm::vec3 forward() const { return orientation * glm::vec3(0.0f, 0.0f, -1.0f); }
    glm::vec3 up() const { return orientation * glm::vec3(0.0f, 1.0f, 0.0f); }
    glm::vec3 eye() const { return target - forward() * distance; }
    renderer::Camera camera(float scene_radius) const;

    /// The point under screen position `p` (pixels, y down) on the virtual unit sphere centred at `center`
    /// with `radius` pixels, in view coordinates (x right, y up, z towards the viewer); outside the sphere,
    /// the nearest point of its rim (Shoemake).
    static glm::vec3 sphere_point(glm::vec2 p, glm::vec2 center, float radius);
    /// The rotation of the object, in view coordinates, for a drag from sphere point a to b: the quaternion
    /// (a.b, a x b) = b a*, a turn by twice the arc's angle about a x b. Rotations of consecutive drags
    /// compose to the rotation of the whole drag (Hamilton's arcs), so the path does not matter.
    static glm::quat drag_rotation(glm::vec3 a, glm::vec3 b);
    /// Turns the object by the drag from `from` to `to` (screen pixels): the camera turns the other way.
    void drag(glm::vec2 from, glm::vec2 to, glm::vec2 center, float radius);
    void pan(float dx_pixels, float dy_pixels, float viewport_height);
    void zoom(float wheel_steps);
};

/// The arcball placed where the orbit camera is (same eye, target and up).
ArcballCamera arcball_from_orbit(const OrbitCamera& orbit);
/// The orbit camera with the arcball's eye and target; its roll (if any) is dropped.
OrbitCamera orbit_from_arcball(const ArcballCamera& arcball);

/// Makes `camera` orthographic with the same view size at `target_distance` as its perspective view.
void make_orthographic(renderer::Camera& camera, float target_distance);

/// The unit direction towards a directional light at `azimuth` degrees around +Y (0 = towards +Z) and
/// `elevation` degrees above the XZ plane: the viewer's light and `--light AZIMUTH,ELEVATION`.
glm::vec3 light_direction(float azimuth_degrees, float elevation_degrees);

/// The command-line flags that reproduce a view: "--view YAW,PITCH,DISTANCE [--ortho] --light AZ,EL".
std::string view_flags_text(const OrbitCamera& orbit, bool orthographic, float light_azimuth_degrees,
                            float light_elevation_degrees);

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
