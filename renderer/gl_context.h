// SPDX-License-Identifier: MIT
#pragma once
// A current OpenGL 4.5 core context, made one of two ways behind one interface: headless through EGL (no
// window, no X server; renders into FBOs) or in a GLFW window. Creation failures throw relief::Error with
// one line saying why (no EGL display, GL version too low, no DISPLAY for a window).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

struct GLFWwindow;

namespace relief::renderer {

struct ContextOptions {
    bool debug = true;            ///< create a debug context and route KHR_debug messages to the log
    bool log_notifications = false;  ///< also log KHR_debug notifications (very chatty on Mesa)
    int window_width = 1280;      ///< window backend only
    int window_height = 720;
    std::string window_title = "Relief";
    bool vsync = true;
};

/// Counts of KHR_debug messages seen since the context was made; tests assert errors == 0.
struct DebugCounters {
    std::uint64_t errors = 0;
    std::uint64_t warnings = 0;
    std::string last_error;
};

class GlContext {
public:
    virtual ~GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    virtual std::string backend_name() const = 0;  ///< "egl-surfaceless", "egl-device", "glfw"
    const DebugCounters& debug_counters() const { return *counters_; }
    void reset_debug_counters() { *counters_ = DebugCounters{}; }

protected:
    GlContext();
    /// Loads GL entry points, checks the version and installs the KHR_debug callback.
    void finish_setup(const ContextOptions& options, std::function<void*(const char*)> get_proc);

private:
    std::unique_ptr<DebugCounters> counters_;
    ContextOptions options_;
};

/// Headless: tries the EGL device platform with a hardware device first (NVIDIA's driver offers it), then
/// Mesa's surfaceless platform.
std::unique_ptr<GlContext> create_headless_context(const ContextOptions& options = {});

class WindowContext : public GlContext {
public:
    ~WindowContext() override;
    std::string backend_name() const override { return "glfw"; }
    GLFWwindow* window() const { return window_; }
    void swap_buffers();
    bool should_close() const;
    void framebuffer_size(int& width, int& height) const;

private:
    friend std::unique_ptr<WindowContext> create_window_context(const ContextOptions& options);
    WindowContext() = default;
    GLFWwindow* window_ = nullptr;
};

/// A GLFW window with a 4.5 core context. Throws when there is no DISPLAY or GLFW cannot make one.
std::unique_ptr<WindowContext> create_window_context(const ContextOptions& options = {});

/// Plain facts about the current context, for `relief info` and benchmark records.
struct GlInfo {
    std::string vendor, renderer, version, glsl_version;
    int major = 0, minor = 0;
    bool core_profile = false;
    int max_tess_level = 0;
    int max_patch_vertices = 0;
    int max_geometry_output_vertices = 0;
    bool has_geometry_shaders = false;
    bool has_tessellation = false;
    int timer_query_bits = 0;
    /// False on software rasterisers (llvmpipe, softpipe, swrast), whose GL_TIME_ELAPSED measures only
    /// command submission; true otherwise.
    bool timer_queries_trustworthy = false;
    std::string timer_query_note;
    /// Most vertices the tessellator may generate in one draw call, 0 = no limit. Mesa's draw module
    /// (llvmpipe, softpipe) indexes every vertex the tessellation evaluation stage emits for one draw in 16 bits
    /// (draw_tess.c), so past 65,536 the indices wrap and later patches are drawn with earlier patches'
    /// vertices: whole patches vanish. Techniques split their patch draws to stay under it.
    std::uint64_t max_tess_vertices_per_draw = 0;
};
GlInfo query_gl_info();

}  // namespace relief::renderer
