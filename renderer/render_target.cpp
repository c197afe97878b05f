// SPDX-License-Identifier: MIT
#include "renderer/render_target.h"

#include "core/error.h"

#include <cstring>
#include <string>

namespace relief::renderer {

RenderTarget::RenderTarget(int width, int height, std::string_view label) : RenderTarget(width, height, label, false) {}

RenderTarget::RenderTarget(int width, int height, std::string_view label, bool surface_uv)
    : width_(width),
      height_(height),
      fbo_(gl::create_framebuffer(label)),
      color_(gl::create_texture(GL_TEXTURE_2D, std::string(label) + ".color")),
      depth_(gl::create_texture(GL_TEXTURE_2D, std::string(label) + ".depth")) {
    if (width <= 0 || height <= 0) throw Error("render target: size " + std::to_string(width) + "x" + std::to_string(height) + " is empty");
    glTextureStorage2D(color_.id(), 1, GL_RGBA8, width, height);
    glTextureParameteri(color_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(color_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureStorage2D(depth_.id(), 1, GL_DEPTH_COMPONENT24, width, height);
    glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, color_.id(), 0);
    glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0);
    if (surface_uv) {
        uv_ = gl::create_texture(GL_TEXTURE_2D, std::string(label) + ".surface_uv");
        glTextureStorage2D(uv_.id(), 1, GL_RG32F, width, height);
        glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT1, uv_.id(), 0);
        const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        glNamedFramebufferDrawBuffers(fbo_.id(), 2, buffers);
    }
    if (glCheckNamedFramebufferStatus(fbo_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        throw Error("render target: framebuffer incomplete");
    }
}

void RenderTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, width_, height_);
}

maps::Image8 RenderTarget::read_rgba8() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
    maps::Image8 img = read_pixels_rgba8(0, 0, width_, height_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return img;
}

maps::ImageF RenderTarget::read_surface_uv() const {
    if (!uv_) return {};
    maps::ImageF img(width_, height_, 2);
    std::vector<float> gl_rows(size_t(width_) * size_t(height_) * 2);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(uv_.id(), 0, GL_RG, GL_FLOAT, GLsizei(gl_rows.size() * sizeof(float)), gl_rows.data());
    const size_t row = size_t(width_) * 2;
    for (int y = 0; y < height_; ++y)
        std::memcpy(&img.pixels[size_t(y) * row], &gl_rows[size_t(height_ - 1 - y) * row], row * sizeof(float));
    return img;
}

maps::Image8 read_pixels_rgba8(int x, int y, int width, int height) {
    maps::Image8 img(width, height, 4, 0, maps::ColorSpace::Srgb);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
    const size_t row = size_t(width) * 4;
    std::vector<std::uint8_t> tmp(row);
    for (int r = 0; r < height / 2; ++r) {
        std::uint8_t* a = img.pixels.data() + size_t(r) * row;
        std::uint8_t* b = img.pixels.data() + size_t(height - 1 - r) * row;
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    return img;
}

}  // namespace relief::renderer
