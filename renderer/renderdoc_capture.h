// SPDX-License-Identifier: MIT
#pragma once
// Frame captures with RenderDoc's in-app API (renderdoc_app.h; Debian: librenderdoc, librenderdoc-dev,
// python3-renderdoc) for `relief render --capture F.rdc` and the viewer's F11. librenderdoc.so is looked up
// at run time (dlopen), so Relief neither links nor needs it; it must be loaded before the GL context is made
// for its hooks to see the context (RTLD_NOLOAD first: a process RenderDoc injected, or one started with
// LD_PRELOAD=librenderdoc.so, already has it). Whether RenderDoc hooks a headless EGL context depends on
// RenderDoc and the driver: end() says when no capture was written.
#include <string>

namespace relief::renderer {

class RenderDocCapture {
public:
    /// Loads RenderDoc and its API (1.4.1 or later); available() tells whether that worked, reason() why not.
    RenderDocCapture();
    bool available() const { return api_ != nullptr; }
    const std::string& reason() const { return reason_; }
    /// Starts capturing the commands of the current context.
    void start();
    /// Ends the capture and moves the file RenderDoc wrote to `path`. Throws relief::Error (one line naming
    /// `path`) when RenderDoc wrote nothing, e.g. because it did not hook the context.
    void end(const std::string& path);
    bool capturing() const { return capturing_; }

private:
    void* api_ = nullptr;  ///< RENDERDOC_API_1_4_1*
    std::string reason_;
    std::string template_;  ///< where RenderDoc writes before the move
    bool capturing_ = false;
};

}  // namespace relief::renderer
