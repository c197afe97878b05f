// SPDX-License-Identifier: MIT
#include "app/viewer/hosts.h"

#include "core/error.h"
#include "maps/image_io.h"
#include "renderer/gl_context.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>
#include <ctime>
#include <thread>

namespace relief::viewer {

namespace {

// Files dropped on the window arrive through a C callback; it finds this through the window's user pointer.
struct DropBox {
    std::vector<std::string> files;
};

void on_drop(GLFWwindow* window, int count, const char** paths) {
    auto* box = static_cast<DropBox*>(glfwGetWindowUserPointer(window));
    for (int i = 0; i < count; ++i) box->files.emplace_back(paths[i]);
}

constexpr int kGlfwKeys[int(Key::Count)] = {GLFW_KEY_W,  GLFW_KEY_A,          GLFW_KEY_S, GLFW_KEY_D,   GLFW_KEY_Q,
                                            GLFW_KEY_E,  GLFW_KEY_F,          GLFW_KEY_R, GLFW_KEY_TAB, GLFW_KEY_F12,
                                            GLFW_KEY_F5, GLFW_KEY_LEFT_SHIFT, GLFW_KEY_I, GLFW_KEY_F11};

std::string timestamped_screenshot_path() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    localtime_r(&t, &tm);
    char name[64];
    std::strftime(name, sizeof name, "relief-%Y%m%d-%H%M%S.png", &tm);
    return name;
}

}  // namespace

int run_viewer_window(const WindowRunOptions& options) {
    ViewerSettings remembered;
    if (!options.viewer.settings_path.empty()) remembered = load_settings(options.viewer.settings_path, nullptr);
    renderer::ContextOptions ctx_options;
    ctx_options.window_width = options.size ? options.size->first : remembered.window_width;
    ctx_options.window_height = options.size ? options.size->second : remembered.window_height;
    ctx_options.window_title = "Relief viewer";
    ctx_options.vsync = options.frames == 0;  // scripted runs go as fast as they can
    const auto since_start = [&options] {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - options.started).count();
    };
    const double before_window_ms = since_start();
    auto context = renderer::create_window_context(ctx_options);
    const double window_ms = since_start();
    GLFWwindow* window = context->window();
    DropBox drops;
    glfwSetWindowUserPointer(window, &drops);
    glfwSetDropCallback(window, on_drop);
    const ViewerImGuiContext imgui(window);

    const renderer::ShaderLibrary library{renderer::default_shader_root()};
    ViewerOptions viewer_options = options.viewer;
    viewer_options.wait_for_scene |= options.frames > 0;  // scripted: the N-th frame shows the scene, however slow the machine
    Viewer viewer(viewer_options, library);
    const double viewer_ms = since_start();

    bool previous[int(Key::Count)] = {};
    double last_time = glfwGetTime();
    glm::vec2 last_mouse(0.0f);
    bool first_mouse = true;
    int frames_done = 0;
    bool complete_reported = false;
    while (!context->should_close() && !viewer.quit_requested()) {
        glfwPollEvents();
        int fb_w = 0, fb_h = 0;
        context->framebuffer_size(fb_w, fb_h);
        if (fb_w <= 0 || fb_h <= 0) {
            // Minimised: nothing to draw into; wait for events without spinning.
            glfwWaitEventsTimeout(0.1);
            last_time = glfwGetTime();
            continue;
        }
        FrameInput in;
        in.framebuffer_width = fb_w;
        in.framebuffer_height = fb_h;
        const double now = glfwGetTime();
        in.dt_seconds = std::clamp(now - last_time, 1e-4, 0.25);
        last_time = now;
        double mx = 0, my = 0;
        glfwGetCursorPos(window, &mx, &my);
        in.mouse = glm::vec2(float(mx), float(my));  // X11: window and framebuffer pixels are the same
        in.mouse_delta = first_mouse ? glm::vec2(0.0f) : in.mouse - last_mouse;
        last_mouse = in.mouse;
        first_mouse = false;
        in.mouse_left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        in.mouse_right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
        in.mouse_middle = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
        for (int k = 0; k < int(Key::Count); ++k) {
            const bool down = glfwGetKey(window, kGlfwKeys[k]) == GLFW_PRESS ||
                              (Key(k) == Key::Shift && glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS);
            in.key_down[k] = down;
            in.key_pressed[k] = down && !previous[k];
            previous[k] = down;
        }
        in.dropped_files = std::move(drops.files);
        drops.files.clear();

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        in.wheel = ImGui::GetIO().MouseWheel;
        viewer.frame(in);
        ImGui::Render();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fb_w, fb_h);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        ++frames_done;

        const bool last_scripted_frame = options.frames > 0 && frames_done >= options.frames;
        std::optional<std::string> shot = viewer.take_screenshot_request();
        if (last_scripted_frame && !options.screenshot_path.empty()) shot = options.screenshot_path;
        if (shot) {
            const std::string path = shot->empty() ? timestamped_screenshot_path() : *shot;
            try {
                maps::save_png(path, read_framebuffer_rgb(0, fb_w, fb_h));
                viewer.report_screenshot(path, "");
                if (last_scripted_frame) std::printf("wrote %s (%dx%d)\n", path.c_str(), fb_w, fb_h);
            } catch (const Error& e) {
                if (last_scripted_frame) throw;
                viewer.report_screenshot(path, e.what());
            }
        }
        context->swap_buffers();
        if (frames_done == 1) {
            glFinish();
            const double ms = since_start();
            std::printf("relief view: first frame after %.0f ms (start-up %.0f, window + GL %.0f, viewer set-up %.0f, first frame %.0f)\n",
                        ms, before_window_ms, window_ms - before_window_ms, viewer_ms - window_ms, ms - viewer_ms);
            std::fflush(stdout);
        }
        if (!complete_reported && viewer.complete_frame_drawn()) {
            complete_reported = true;
            glFinish();
            std::printf("relief view: first complete frame (every pane, default maps) after %.0f ms\n", since_start());
            std::fflush(stdout);
        }
        if (last_scripted_frame) break;
    }
    // Scripted runs (--frames, --screenshot: CI, docs) read the settings but never write them: a screenshot
    // job must not change what the user's next session opens with.
    if (options.frames == 0) viewer.save_settings_now();
    return 0;
}

}  // namespace relief::viewer
