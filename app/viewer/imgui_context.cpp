// SPDX-License-Identifier: MIT
// The ImGui set-up both hosts share (hosts.h): the context, its settings and style, and the backends.
#include "app/viewer/hosts.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace relief::viewer {

void apply_viewer_style() {
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    style.FrameRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.WindowBorderSize = 0.0f;
    style.ItemSpacing = ImVec2(6.0f, 5.0f);
    style.Colors[ImGuiCol_WindowBg] = ImVec4(0.09f, 0.10f, 0.12f, 0.97f);
    style.Colors[ImGuiCol_Header] = ImVec4(0.20f, 0.30f, 0.45f, 0.85f);
}

ViewerImGuiContext::ViewerImGuiContext(GLFWwindow* window) : window_(window) {
    IMGUI_CHECKVERSION();
    context_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(context_);
    ImGui::GetIO().IniFilename = nullptr;  // settings live in the viewer's JSON, not imgui.ini
    apply_viewer_style();
    if (window_) ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 450");
}

ViewerImGuiContext::~ViewerImGuiContext() {
    // ImGui's backends are global per ImGui context: torn down with it, in the reverse order.
    ImGui::SetCurrentContext(context_);
    ImGui_ImplOpenGL3_Shutdown();
    if (window_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(context_);
}

void ViewerImGuiContext::make_current() const { ImGui::SetCurrentContext(context_); }

}  // namespace relief::viewer
