// SPDX-License-Identifier: MIT
#pragma once
// An offscreen target: RGBA8 colour texture (holding sRGB-encoded codes, see shaders/common/color.glsl)
// plus a 24-bit depth buffer. Headless renders and the viewer's panes draw into these.
#include "maps/image.h"
#include "renderer/gl/objects.h"

namespace relief::renderer {

class RenderTarget {
public:
    RenderTarget() = default;
    RenderTarget(int width, int height, std::string_view label);
    /// With `surface_uv`, a second colour target (RG32F, draw buffer 1) receives the uv each pixel shows
    /// (shaders/techniques/common/output.glsl).
    RenderTarget(int width, int height, std::string_view label, bool surface_uv);

    void bind() const;  ///< binds the FBO and sets the viewport to the whole target
    int width() const { return width_; }
    int height() const { return height_; }
    GLuint color_texture() const { return color_.id(); }
    GLuint framebuffer() const { return fbo_.id(); }
    /// Reads the colour buffer back as RGBA8, top row first (GL's rows are bottom first).
    maps::Image8 read_rgba8() const;
    /// Reads the surface-uv target (2 channels, top row first); empty without one.
    maps::ImageF read_surface_uv() const;
    bool has_surface_uv() const { return bool(uv_); }

private:
    int width_ = 0, height_ = 0;
    gl::Framebuffer fbo_;
    gl::Texture color_, depth_, uv_;
};

/// Reads a rectangle of the currently bound read framebuffer as RGBA8, top row first.
maps::Image8 read_pixels_rgba8(int x, int y, int width, int height);

}  // namespace relief::renderer
