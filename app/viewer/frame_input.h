// SPDX-License-Identifier: MIT
#pragma once
// What the host hands the viewer each frame: framebuffer size, mouse, keys, dropped files.
#include <glad/gl.h>
#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace relief::viewer {

/// Keys the viewer reacts to (the host maps its own key codes to these).
enum class Key { W, A, S, D, Q, E, F, R, Tab, F12, F5, Shift, I, F11, Count };

struct FrameInput {
    int framebuffer_width = 0, framebuffer_height = 0;  ///< 0 x 0 while minimised: nothing is drawn
    GLuint output_framebuffer = 0;  ///< where the frame goes: 0 = the window, or the headless host's FBO
    double dt_seconds = 1.0 / 60.0;
    glm::vec2 mouse{0.0f};  ///< framebuffer pixels, y down
    glm::vec2 mouse_delta{0.0f};
    bool mouse_left = false, mouse_right = false, mouse_middle = false;
    float wheel = 0.0f;
    bool key_down[int(Key::Count)] = {};
    bool key_pressed[int(Key::Count)] = {};  ///< went down this frame
    std::vector<std::string> dropped_files;
    bool down(Key k) const { return key_down[int(k)]; }
    bool pressed(Key k) const { return key_pressed[int(k)]; }
};

}  // namespace relief::viewer
