// SPDX-License-Identifier: MIT
#pragma once
// The two hosts of the viewer. The window host opens a GLFW window (X11 or Xvfb), runs the ImGui GLFW and
// OpenGL3 backends and the frame loop, and handles screenshots, drag and drop and minimising. The headless
// host draws the same frames, UI included, into an FBO of an EGL context with only the OpenGL3 backend, for
// golden tests of the panels without an X server.
#include "app/viewer/viewer.h"
#include "maps/image.h"

#include <chrono>
#include <functional>
#include <optional>
#include <string>

struct GLFWwindow;
struct ImGuiContext;

namespace relief::viewer {

struct WindowRunOptions {
    ViewerOptions viewer;
    std::optional<std::pair<int, int>> size;  ///< window size; default: remembered in the settings
    std::string screenshot_path;              ///< with frames > 0: written after the last frame
    int frames = 0;                           ///< > 0: render this many frames, then exit
    std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();  ///< for time to first frame
};

/// Runs the viewer in a window until it is closed (or for `frames` frames). Returns the exit code.
/// Throws relief::Error when no window can be made (no DISPLAY) or the screenshot cannot be written.
int run_viewer_window(const WindowRunOptions& options);

/// Reads the current read framebuffer's colour as an opaque RGB image (top row first).
maps::Image8 read_framebuffer_rgb(GLuint framebuffer, int width, int height);

/// Needs a current (headless) GL context. Owns an ImGui context for its lifetime.
class HeadlessHost {
public:
    HeadlessHost(int width, int height);
    ~HeadlessHost();
    HeadlessHost(const HeadlessHost&) = delete;
    HeadlessHost& operator=(const HeadlessHost&) = delete;

    /// Renders one frame of `viewer` with `input` (its size and output framebuffer are filled in) and
    /// returns the picture, UI included.
    maps::Image8 render(Viewer& viewer, FrameInput input = {});
    /// A frame with a 0 x 0 framebuffer, as a minimised window gives.
    void render_minimised(Viewer& viewer);
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_, height_;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Relief's ImGui look (dark, rounded, readable at 1280x720); both hosts use it.
void apply_viewer_style();

/// The ImGui context of a host, set up alike for both: IMGUI_CHECKVERSION, no imgui.ini (the settings live in
/// the viewer's JSON), apply_viewer_style, the OpenGL3 backend (GLSL 450) and, given a window, the GLFW backend
/// for its input. Current once made; the backends are shut down with it. Needs a current GL context.
class ViewerImGuiContext {
public:
    explicit ViewerImGuiContext(GLFWwindow* window = nullptr);
    ~ViewerImGuiContext();
    ViewerImGuiContext(const ViewerImGuiContext&) = delete;
    ViewerImGuiContext& operator=(const ViewerImGuiContext&) = delete;
    /// Makes it ImGui's current context (a test may hold several hosts).
    void make_current() const;

private:
    ImGuiContext* context_ = nullptr;
    GLFWwindow* window_ = nullptr;
};

}  // namespace relief::viewer
