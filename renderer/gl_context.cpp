// SPDX-License-Identifier: MIT
#include "renderer/gl_context.h"

#include "core/error.h"
#include "renderer/gl/gl.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace relief::renderer {

namespace {

void GLAPIENTRY on_debug_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei,
                                 const GLchar* message, const void* user) {
    auto* counters = static_cast<DebugCounters*>(const_cast<void*>(user));
    // Compiler diagnostics arrive through ShaderError with file:line mapped; here they would be duplicates
    // with raw source-string numbers.
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
    if (type == GL_DEBUG_TYPE_ERROR) {
        ++counters->errors;
        counters->last_error = message;
        std::fprintf(stderr, "GL error [%u]: %s\n", id, message);
    } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
        ++counters->warnings;
        std::fprintf(stderr, "GL warning [%u]: %s\n", id, message);
    }
}

}  // namespace

GlContext::GlContext() : counters_(std::make_unique<DebugCounters>()) {}

void GlContext::finish_setup(const ContextOptions& options, std::function<void*(const char*)> get_proc) {
    options_ = options;
    const int version = gladLoadGLUserPtr(
        [](void* user, const char* name) -> GLADapiproc {
            return reinterpret_cast<GLADapiproc>((*static_cast<std::function<void*(const char*)>*>(user))(name));
        },
        &get_proc);
    if (version == 0) throw Error("OpenGL: cannot load GL entry points from the context");
    const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major * 10 + minor < 45) {
        throw Error("OpenGL: version " + std::to_string(major) + "." + std::to_string(minor) +
                    " is too low; Relief needs 4.5 core");
    }
    if (options.debug) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // messages arrive on the call that caused them
        glDebugMessageCallback(on_debug_message, counters_.get());
        glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr,
                              options.log_notifications ? GL_TRUE : GL_FALSE);
    }
}

// ---------------------------------------------------------------------------------------------------------------------

GlInfo query_gl_info() {
    GlInfo info;
    auto str = [](GLenum e) {
        const auto* s = reinterpret_cast<const char*>(glGetString(e));
        return std::string(s ? s : "");
    };
    info.vendor = str(GL_VENDOR);
    info.renderer = str(GL_RENDERER);
    info.version = str(GL_VERSION);
    info.glsl_version = str(GL_SHADING_LANGUAGE_VERSION);
    glGetIntegerv(GL_MAJOR_VERSION, &info.major);
    glGetIntegerv(GL_MINOR_VERSION, &info.minor);
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    info.core_profile = (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
    const bool gl40 = info.major > 4 || (info.major == 4 && info.minor >= 0);
    info.has_tessellation = gl40;
    info.has_geometry_shaders = info.major > 3 || (info.major == 3 && info.minor >= 2);
    if (info.has_tessellation) {
        glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &info.max_tess_level);
        glGetIntegerv(GL_MAX_PATCH_VERTICES, &info.max_patch_vertices);
    }
    if (info.has_geometry_shaders) glGetIntegerv(GL_MAX_GEOMETRY_OUTPUT_VERTICES, &info.max_geometry_output_vertices);
    glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &info.timer_query_bits);
    const bool software = info.renderer.find("llvmpipe") != std::string::npos ||
                          info.renderer.find("softpipe") != std::string::npos ||
                          info.renderer.find("SWR") != std::string::npos ||
                          info.renderer.find("swrast") != std::string::npos;
    info.timer_queries_trustworthy = info.timer_query_bits > 0 && !software;
    // RELIEF_TIMING=glfinish times with glFinish + steady clock even where timer queries are trusted, so
    // scripts/gpu-check.sh can put the two side by side.
    if (const char* timing = std::getenv("RELIEF_TIMING"); timing && std::string(timing) == "glfinish")
        info.timer_queries_trustworthy = false;
    const bool mesa_draw_module = info.renderer.find("llvmpipe") != std::string::npos ||
                                  info.renderer.find("softpipe") != std::string::npos;
    if (mesa_draw_module) info.max_tess_vertices_per_draw = 65535;
    if (software) {
        info.timer_query_note = "software rasteriser: GL_TIME_ELAPSED measures only command submission; "
                                "Relief times with glFinish + CPU clock here";
    } else if (info.timer_query_bits == 0) {
        info.timer_query_note = "no timer query bits";
    } else {
        info.timer_query_note = "hardware timer queries";
    }
    return info;
}

}  // namespace relief::renderer
