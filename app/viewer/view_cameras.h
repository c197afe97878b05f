// SPDX-License-Identifier: MIT
#pragma once
// The viewer's cameras (orbit, arcball, free fly) over the current mesh: how they fit it (the seed's
// FitModelFromAbove / FitModelFront / FitModelAnyAngle), follow the mouse and keys, and which one the panes
// draw from; and the light the settings describe. The Scene panel edits the cameras' fields directly.
#include "app/viewer/cameras.h"
#include "app/viewer/frame_input.h"
#include "app/viewer/layout.h"
#include "app/viewer/settings.h"
#include "mesh/mesh.h"
#include "renderer/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace relief::viewer {

/// Which framing fit() gives.
enum class Fit { FromAbove, Front, ThisAngle };

class ViewCameras {
public:
    /// --view YAW,PITCH[,DISTANCE]: the orbit camera's angles for the first mesh, its distance fitted to the
    /// panes when absent.
    struct InitialView {
        float yaw_degrees = 0.0f, pitch_degrees = -20.0f;
        std::optional<float> distance;
    };

    OrbitCamera orbit;
    FlyCamera fly;
    ArcballCamera arcball;

    /// Applied at the first fit instead of that fit's own angles.
    void set_initial_view(InitialView view) { initial_view_ = view; }
    /// A new mesh: the orbit camera starts over and fits the mesh at the next update(), when the panes'
    /// aspect is known.
    void set_mesh(const mesh::Mesh& mesh);
    float scene_radius() const { return scene_radius_; }
    /// Fits `mode`'s view to the mesh at the last pane aspect; the other cameras follow the orbit camera.
    void fit(Fit which, CameraMode mode);
    /// Once a frame: the panes' aspect (width / height of the first pane) and a fit that is due.
    void update(float pane_aspect, CameraMode mode);
    /// Free fly's W/A/S/D/Q/E when `keys`, drags and the wheel inside `scene_area` when `mouse` (each false
    /// while the UI wants it).
    void handle_input(const FrameInput& in, Rect scene_area, CameraMode mode, bool keys, bool mouse);
    /// The camera the panes draw from: `mode`'s, made orthographic at its target distance when asked.
    renderer::Camera camera(CameraMode mode, bool orthographic) const;
    /// `--view Y,P,D [--ortho] --light A,E`, the flags that give this view in `relief render`; empty in free
    /// fly (it has no orbit equivalent).
    std::string view_flags(const ViewerSettings& settings) const;

private:
    std::vector<glm::vec3> points_;  ///< the mesh's positions, for the fits
    float scene_radius_ = 1.0f;
    float pane_aspect_ = 16.0f / 9.0f;
    std::optional<Fit> pending_fit_;
    std::optional<InitialView> initial_view_;
};

/// Sets `light` as `settings` describe it for a scene of `scene_radius` (a point light sits at its distance
/// times the radius); the scene's ambient stays.
void apply_light_settings(const LightSettings& settings, float scene_radius, renderer::Light& light);
/// Turns an animated light by its speed over `dt_seconds`.
void animate_light(LightSettings& settings, double dt_seconds);

}  // namespace relief::viewer
