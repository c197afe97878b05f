// SPDX-License-Identifier: MIT
#include "core/error.h"
#include "renderer/gl/gl.h"
#include "renderer/gl_context.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>

namespace relief::renderer {

namespace {
std::string g_glfw_error;  // GLFW reports errors through a C callback with no user pointer
void on_glfw_error(int, const char* description) { g_glfw_error = description; }
}  // namespace

std::unique_ptr<WindowContext> create_window_context(const ContextOptions& options) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) throw Error("window: no DISPLAY for a window (run under X or Xvfb, or use a headless command)");
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) throw Error("window: GLFW cannot start: " + g_glfw_error);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    GLFWwindow* window = glfwCreateWindow(options.window_width, options.window_height, options.window_title.c_str(),
                                          nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        throw Error("window: cannot create a GL 4.5 core window (" + g_glfw_error + ")");
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(options.vsync ? 1 : 0);
    std::unique_ptr<WindowContext> ctx(new WindowContext());
    ctx->window_ = window;
    ctx->finish_setup(options, [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
    return ctx;
}

WindowContext::~WindowContext() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

void WindowContext::swap_buffers() { glfwSwapBuffers(window_); }
bool WindowContext::should_close() const { return glfwWindowShouldClose(window_) != 0; }
void WindowContext::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

}  // namespace relief::renderer
