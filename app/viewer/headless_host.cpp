// SPDX-License-Identifier: MIT
#include "app/viewer/hosts.h"

#include "renderer/render_target.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace relief::viewer {

struct HeadlessHost::Impl {
    ViewerImGuiContext imgui;  // the OpenGL3 backend only: no window, no GLFW
    renderer::RenderTarget target;
};

HeadlessHost::HeadlessHost(int width, int height) : width_(width), height_(height), impl_(std::make_unique<Impl>()) {
    impl_->target = renderer::RenderTarget(width, height, "viewer.headless");
}

HeadlessHost::~HeadlessHost() = default;

maps::Image8 HeadlessHost::render(Viewer& viewer, FrameInput input) {
    impl_->imgui.make_current();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width_), float(height_));
    io.DeltaTime = float(input.dt_seconds > 0 ? input.dt_seconds : 1.0 / 60.0);
    io.MousePos = ImVec2(input.mouse.x, input.mouse.y);
    io.MouseDown[0] = input.mouse_left;
    io.MouseDown[1] = input.mouse_right;
    io.MouseDown[2] = input.mouse_middle;
    io.MouseWheel = input.wheel;
    input.framebuffer_width = width_;
    input.framebuffer_height = height_;
    input.output_framebuffer = impl_->target.framebuffer();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    viewer.frame(input);
    ImGui::Render();
    impl_->target.bind();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return read_framebuffer_rgb(impl_->target.framebuffer(), width_, height_);
}

void HeadlessHost::render_minimised(Viewer& viewer) {
    impl_->imgui.make_current();
    ImGui::GetIO().DisplaySize = ImVec2(0.0f, 0.0f);
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    viewer.frame(FrameInput{});
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

maps::Image8 read_framebuffer_rgb(GLuint framebuffer, int width, int height) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    if (framebuffer == 0) glReadBuffer(GL_BACK);
    const maps::Image8 rgba = renderer::read_pixels_rgba8(0, 0, width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    maps::Image8 rgb(width, height, 3, 0, maps::ColorSpace::Srgb);
    for (size_t i = 0, n = size_t(width) * size_t(height); i < n; ++i) {
        for (int c = 0; c < 3; ++c) rgb.pixels[i * 3 + size_t(c)] = rgba.pixels[i * 4 + size_t(c)];
    }
    return rgb;
}

}  // namespace relief::viewer
