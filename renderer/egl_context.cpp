// SPDX-License-Identifier: MIT
// Headless GL through EGL. Order of platforms: the EGL device platform with a hardware device (NVIDIA's
// driver offers it and it needs no X server), then Mesa's surfaceless platform (llvmpipe here).
#include "core/error.h"
#include "renderer/gl/gl.h"
#include "renderer/gl_context.h"

#include <glad/egl.h>

#include <cstring>
#include <string>
#include <vector>

namespace relief::renderer {

namespace {

bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    }
    return false;
}

class EglContext final : public GlContext {
public:
    EglContext(const ContextOptions& options) {
        // Loading against EGL_NO_DISPLAY gives only EGL 1.0 + client extensions; reload after eglInitialize
        // (see docs/ARCHITECTURE.md, "EGL pitfalls").
        if (!gladLoaderLoadEGL(EGL_NO_DISPLAY)) throw Error("EGL: cannot load libEGL");
        const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!has_extension(client_ext, "EGL_EXT_platform_base") || !eglGetPlatformDisplayEXT) {
            throw Error("EGL: no EGL display (the driver lacks EGL_EXT_platform_base)");
        }
        display_ = open_hardware_device(client_ext);
        if (display_ != EGL_NO_DISPLAY) {
            backend_ = "egl-device";
        } else if (has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
            display_ = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
            backend_ = "egl-surfaceless";
        }
        EGLint major = 0, minor = 0;
        if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor)) {
            throw Error("EGL: no EGL display (neither a GPU device nor Mesa's surfaceless platform is available)");
        }
        gladLoaderLoadEGL(display_);
        if (!eglBindAPI(EGL_OPENGL_API)) throw Error("EGL: the display cannot run desktop OpenGL");
        // Headless configs support only pbuffers: asking for the default WINDOW_BIT would find none.
        const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                         EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                         EGL_DEPTH_SIZE, 24, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count == 0) {
            throw Error("EGL: no RGBA8/depth-24 OpenGL config on this display");
        }
        const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                          EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                          EGL_CONTEXT_OPENGL_DEBUG, options.debug ? EGL_TRUE : EGL_FALSE, EGL_NONE};
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
        if (context_ == EGL_NO_CONTEXT) {
            eglTerminate(display_);
            throw Error("EGL: cannot create an OpenGL 4.5 core context (GL version too low?)");
        }
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            eglDestroyContext(display_, context_);
            eglTerminate(display_);
            throw Error("EGL: cannot make the context current without a surface");
        }
        finish_setup(options, [](const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); });
    }
    ~EglContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    std::string backend_name() const override { return backend_; }

private:
    EGLDisplay open_hardware_device(const char* client_ext) {
        if (!has_extension(client_ext, "EGL_EXT_device_enumeration") ||
            !has_extension(client_ext, "EGL_EXT_platform_device") || !eglQueryDevicesEXT) {
            return EGL_NO_DISPLAY;
        }
        EGLint n = 0;
        if (!eglQueryDevicesEXT(0, nullptr, &n) || n <= 0) return EGL_NO_DISPLAY;
        std::vector<EGLDeviceEXT> devices(static_cast<size_t>(n));
        eglQueryDevicesEXT(n, devices.data(), &n);
        for (EGLDeviceEXT dev : devices) {
            const char* dev_ext = eglQueryDeviceStringEXT ? eglQueryDeviceStringEXT(dev, EGL_EXTENSIONS) : nullptr;
            // Mesa lists its software rasteriser as a device too; surfaceless is the same thing there.
            if (has_extension(dev_ext, "EGL_MESA_device_software")) continue;
            EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, dev, nullptr);
            if (d != EGL_NO_DISPLAY) return d;
        }
        return EGL_NO_DISPLAY;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    std::string backend_;
};

}  // namespace

std::unique_ptr<GlContext> create_headless_context(const ContextOptions& options) {
    return std::make_unique<EglContext>(options);
}

}  // namespace relief::renderer
