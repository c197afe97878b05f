// SPDX-License-Identifier: MIT
#include "app/viewer/pane_renderer.h"

#include "app/viewer/viewer_programs.h"
#include "renderer/basic_scene.h"
#include "renderer/pipeline_state.h"

#include <optional>

namespace relief::viewer {

PaneRenderer::PaneRenderer(const renderer::ShaderLibrary& library, bool timer_queries_trustworthy)
    : timer_queries_trustworthy_(timer_queries_trustworthy),
      // Built on first use: most sessions never open most debug views.
      lines_program_(library, debug_lines_program(), true),
      solid_program_(library, wireframe_program(), true),
      fallback_program_(library, renderer::basic_scene_programs()[1], true),
      basis_angle_(library) {
    for (const renderer::ProgramDesc& d : debug_surface_programs()) debug_programs_.emplace_back(library, d, true);
}

void PaneRenderer::set_panes(const std::vector<TechniquePane*>& sources) {
    panes_.clear();
    for (TechniquePane* source : sources) {
        Pane p;
        p.source = source;
        p.timer = std::make_unique<renderer::PaneTimer>(timer_queries_trustworthy_);
        panes_.push_back(std::move(p));
    }
}

std::vector<HotProgram*> PaneRenderer::own_programs() {
    std::vector<HotProgram*> own{&lines_program_, &solid_program_, &fallback_program_, &basis_angle_.program()};
    for (HotProgram& p : debug_programs_) own.push_back(&p);
    return own;
}

std::vector<const HotProgram*> PaneRenderer::own_programs() const {
    std::vector<const HotProgram*> own{&lines_program_, &solid_program_, &fallback_program_, &basis_angle_.program()};
    for (const HotProgram& p : debug_programs_) own.push_back(&p);
    return own;
}

bool PaneRenderer::render(GLuint framebuffer, int width, int height, Rect scene_area, const renderer::SceneView& view,
                          const PaneFrame& frame) {
    const ViewerSettings& settings = frame.settings;
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.11f, 0.11f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const std::vector<PanePlacement> placements =
        place_panes(settings.layout, int(panes_.size()), scene_area, settings.wipe_position);
    if (frame.scene) frame.scene->view() = view;  // every technique reads the camera and light from here
    last_triangles_ = 0;
    bool complete = frame.scene_ready && !frame.scene_preparing && !placements.empty();
    for (size_t i = 0; i < placements.size(); ++i) {
        Pane& pane = panes_[i];
        const Rect& r = placements[i].render;
        if (r.empty()) continue;
        if (!frame.scene_ready) {
            pane.target = renderer::RenderTarget{};
            continue;  // before the first scene: labels say "preparing"
        }
        render_pane(pane, r, view, frame);
        complete &= !frame.scene ||
                    (pane.source->ready() && frame.drawn_values.count(pane.drawn_key()) && scene_of(pane, frame));
        if (settings.error_heat_map && !pane.source->info().is_ground_truth) apply_heat_map(pane, r, frame);
        last_triangles_ += size_t(pane.triangles);
        const Rect& vis = placements[i].visible;
        if (vis.empty()) continue;
        const int sx = vis.x - r.x, sy = r.height - (vis.y - r.y) - vis.height;
        const int dy = height - (vis.y + vis.height);
        glBlitNamedFramebuffer(pane.target.framebuffer(), framebuffer, sx, sy, sx + vis.width, sy + vis.height, vis.x,
                               dy, vis.x + vis.width, dy + vis.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
    renderer::apply(renderer::PipelineState{.depth_test = false, .cull_back_faces = false});
    return complete;
}

void PaneRenderer::bind_own_uniforms(const renderer::SceneView& view, int width, int height, const PaneFrame& frame) {
    uniforms_.upload(renderer::make_frame_uniforms(view, width, height),
                     renderer::make_object_uniforms(view, frame.albedo.present()));
    uniforms_.bind();
    glBindTextureUnit(RELIEF_TEX_HEIGHT, frame.height.texture.id());
    glBindTextureUnit(RELIEF_TEX_NORMAL, frame.normal.texture.id());
    glBindTextureUnit(RELIEF_TEX_ALBEDO, frame.albedo.texture.id());
}

renderer::TechniqueScene* PaneRenderer::scene_of(const Pane& pane, const PaneFrame& frame) {
    if (pane.scene_key.empty() || !frame.scene) return frame.scene;
    return frame.scene_for ? frame.scene_for(pane.scene_key) : nullptr;
}

void PaneRenderer::render_pane(Pane& pane, const Rect& rect, const renderer::SceneView& view, const PaneFrame& frame) {
    const ViewerSettings& settings = frame.settings;
    // With the heat map, each pane also writes the surface uv it shows (for the position error).
    const bool want_uv = settings.error_heat_map;
    if (pane.target.width() != rect.width || pane.target.height() != rect.height ||
        pane.target.has_surface_uv() != want_uv) {
        pane.target = renderer::RenderTarget(rect.width, rect.height, "viewer.pane." + pane.source->id(), want_uv);
    }
    pane.target.bind();
    const bool fetches = settings.debug_view == DebugView::Fetches;  // technique panes, the parallax family counting
    const bool technique =
        (settings.debug_view == DebugView::Off || fetches) && frame.scene && pane.source->ensure_built();
    // PaneTimer: glFinish + steady clock where GL timer queries cannot be trusted (llvmpipe), else GL_TIME_ELAPSED.
    pane.timer->begin();
    // A pane of its own scene values draws in its own scene (null while that is made: the pane stays empty).
    renderer::TechniqueScene* const scene = scene_of(pane, frame);
    const auto drawn = frame.drawn_values.find(pane.drawn_key());
    if (technique && scene && drawn != frame.drawn_values.end()) {
        // What the GPU assembled (GL_PRIMITIVES_GENERATED), read a frame or more later when it is available, so
        // the count never waits for the GPU.
        if (!pane.primitives_query) pane.primitives_query = renderer::gl::create_query(GL_PRIMITIVES_GENERATED);
        if (pane.primitives_pending) {
            GLuint available = 0;
            glGetQueryObjectuiv(pane.primitives_query.id(), GL_QUERY_RESULT_AVAILABLE, &available);
            if (available) {
                GLuint64 count = 0;
                glGetQueryObjectui64v(pane.primitives_query.id(), GL_QUERY_RESULT, &count);
                pane.primitives_generated = count;
                pane.primitives_pending = false;
            }
        }
        const bool count_primitives = !pane.primitives_pending;
        if (count_primitives) glBeginQuery(GL_PRIMITIVES_GENERATED, pane.primitives_query.id());
        pane.triangles = (fetches ? pane.source->draw_fetch_view(*scene, drawn->second, rect.width, rect.height)
                                  : pane.source->draw(*scene, drawn->second, rect.width, rect.height))
                             .triangles_drawn;
        if (!fetches) pane.triangles_estimate = pane.source->triangles_estimate(*scene, drawn->second);
        if (count_primitives) {
            glEndQuery(GL_PRIMITIVES_GENERATED);
            pane.primitives_pending = true;
            if (frame.deterministic) {  // this frame's count in this frame's label, whatever the host's timing
                GLuint64 count = 0;
                glGetQueryObjectui64v(pane.primitives_query.id(), GL_QUERY_RESULT, &count);
                pane.primitives_generated = count;
                pane.primitives_pending = false;
            }
        }
        // The wireframe of what the technique drew: its displaced triangles, not the base mesh (tessellation's
        // and the GS's through their wire pass, ShaderTechnique::Config::wire_pass).
        if (settings.wireframe)
            pane.source->draw_wireframe(*scene, drawn->second, rect.width, rect.height, kWireframeColor);
        if (std::optional<std::string> refused = pane.source->take_new_budget_error())
            frame.messages.add(MessageLevel::Error, *refused);
    } else if (technique) {  // a pane just shown whose own mesh or scene is still being made: empty until it is in
        glClearColor(renderer::kBackgroundSrgb, renderer::kBackgroundSrgb, renderer::kBackgroundSrgb, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        pane.triangles = 0;
    } else {
        glClearColor(renderer::kBackgroundSrgb, renderer::kBackgroundSrgb, renderer::kBackgroundSrgb, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        bind_own_uniforms(view, rect.width, rect.height, frame);
        if (settings.debug_view == DebugView::BasisAngle) {
            basis_angle_.draw(frame.scene, view, pane.target, frame.messages);
        } else if (settings.debug_view != DebugView::Off && !fetches) {
            draw_debug_view(frame);
        } else if (fallback_program_.ensure_built()) {  // plain smooth shading
            renderer::apply(renderer::PipelineState{});
            glUseProgram(fallback_program_.id());
            frame.mesh.draw();
            glUseProgram(0);
        }
        pane.triangles = frame.mesh_triangles;
    }
    const bool base_wireframe = settings.wireframe && !technique;  // else drawn above
    if (base_wireframe || settings.show_normals || settings.show_tangents || settings.show_bitangents ||
        settings.debug_view == DebugView::TbnBasis) {
        pane.target.bind();
        bind_own_uniforms(view, rect.width, rect.height, frame);
        draw_overlays(frame, base_wireframe);
    }
    pane.timer->end();
    pane.timing_source = pane.timer->source();
    const std::vector<double> times = pane.timer->frame_times(false);
    if (!times.empty()) pane.cost.add(float(times.back()));
    if (times.size() > 1000) pane.timer = std::make_unique<renderer::PaneTimer>(timer_queries_trustworthy_);
}

void PaneRenderer::apply_heat_map(Pane& pane, const Rect& rect, const PaneFrame& frame) {
    // The ground truth drawn at this pane's size, then renderer::error_heat_map (the same measure as
    // `relief render --heat-map`) written over the pane's picture. The truth is the base scene's, for a pane of
    // its own scene values too (as relief render measures them): a scene choice's own error shows.
    TechniquePane* truth = frame.truth;
    if (!truth || !frame.scene || !truth->ensure_built() || frame.settings.debug_view != DebugView::Off) return;
    if (truth_target_.width() != rect.width || truth_target_.height() != rect.height) {
        truth_target_ = renderer::RenderTarget(rect.width, rect.height, "viewer.truth", true);
    }
    truth_target_.bind();
    const auto drawn = frame.drawn_values.find(truth->id());
    if (drawn == frame.drawn_values.end()) return;  // its mesh is still being made
    // A pane with self-shadowing on is compared with a self-shadowed truth (as in relief render): the more
    // correct image must not score worse.
    ParamValues truth_values = drawn->second;
    const auto pane_values = frame.drawn_values.find(pane.drawn_key());
    const bool shadowed = pane_values != frame.drawn_values.end() && pane_values->second.find("shadows") &&
                          pane_values->second.get_bool("shadows") && truth_values.find("shadows");
    if (shadowed) truth_values.set("shadows", 1.0);
    truth->draw(*frame.scene, truth_values, rect.width, rect.height);
    const maps::Image8 truth_image = truth_target_.read_rgba8();
    const maps::Image8 pane_image = pane.target.read_rgba8();
    pane.error = renderer::measure_error(pane_image, truth_image, 0.05);
    pane.error_against_shadowed_truth = shadowed;
    const maps::ImageF& heights = frame.scene->heights();
    renderer::measure_uv_error(pane.error, pane_image, truth_image, pane.target.read_surface_uv(),
                               truth_target_.read_surface_uv(), glm::vec2(float(heights.width), float(heights.height)));
    maps::Image8 heat = renderer::error_heat_map(pane_image, truth_image, renderer::kHeatMapFullScale);
    // The legend (the colour ramp with its values) in the pane's lower right corner, as relief render draws it.
    renderer::draw_heat_map_legend(heat, heat.width - 4, heat.height - 4, heat.width >= 600 ? 2 : 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int y = 0; y < heat.height; ++y) {
        glTextureSubImage2D(pane.target.color_texture(), 0, 0, heat.height - 1 - y, heat.width, 1, GL_RGBA,
                            GL_UNSIGNED_BYTE, &heat.pixels[heat.index(0, y)]);
    }
}

void PaneRenderer::draw_debug_view(const PaneFrame& frame) {
    HotProgram& program = debug_programs_[size_t(int(frame.settings.debug_view) - 1)];
    if (!program.ensure_built()) return;
    renderer::apply(renderer::PipelineState{});
    glUseProgram(program.id());
    if (const GLint loc = glGetUniformLocation(program.id(), "u_y_range"); loc >= 0)
        glProgramUniform2f(program.id(), loc, frame.mesh_y_range.x, frame.mesh_y_range.y);
    frame.mesh.draw();
    glUseProgram(0);
}

void PaneRenderer::draw_overlays(const PaneFrame& frame, bool base_wireframe) {
    const ViewerSettings& settings = frame.settings;
    if (base_wireframe && solid_program_.ensure_built()) {
        renderer::apply(renderer::PipelineState{.depth_write = false, .wireframe = true});
        glDepthFunc(GL_LEQUAL);
        glEnable(GL_POLYGON_OFFSET_LINE);
        glPolygonOffset(-1.0f, -1.0f);
        glUseProgram(solid_program_.id());
        glProgramUniform4f(solid_program_.id(), 0, kWireframeColor.r, kWireframeColor.g, kWireframeColor.b, 1.0f);
        frame.mesh.draw();
        glDisable(GL_POLYGON_OFFSET_LINE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    const bool tbn = settings.debug_view == DebugView::TbnBasis;
    const int mask = (settings.show_normals || tbn ? 1 : 0) | (settings.show_tangents || tbn ? 2 : 0) |
                     (settings.show_bitangents || tbn ? 4 : 0);
    if (mask && lines_program_.ensure_built()) {
        renderer::apply(renderer::PipelineState{.cull_back_faces = false});
        glUseProgram(lines_program_.id());
        glProgramUniform1i(lines_program_.id(), 0, mask);
        glProgramUniform1f(lines_program_.id(), 1, settings.debug_line_length * frame.scene_radius);
        frame.mesh.draw(GL_POINTS);
    }
    glUseProgram(0);
}

void reload_all_programs(const std::vector<std::unique_ptr<TechniquePane>>& techniques, PaneRenderer& panes,
                         MessageLog& messages) {
    for (const auto& t : techniques)
        if (t->ready() || !t->error().empty()) t->rebuild();
    for (HotProgram* p : panes.own_programs()) {
        if (!p->built()) continue;
        p->rebuild();
        if (!p->error().empty()) messages.add(MessageLevel::Error, p->error());
    }
}

void reload_changed_programs(const std::vector<std::unique_ptr<TechniquePane>>& techniques, PaneRenderer& panes,
                             MessageLog& messages) {
    for (const auto& t : techniques) {
        const std::string before = t->error();
        if (!t->reload_if_changed()) continue;
        if (!t->error().empty()) {
            if (t->error() != before) messages.add(MessageLevel::Error, t->error());
        } else {
            messages.add(MessageLevel::Info, t->info().display_name + ": shaders reloaded");
        }
    }
    for (HotProgram* p : panes.own_programs()) {
        const std::string before = p->error();
        if (!p->reload_if_changed()) continue;
        if (!p->error().empty()) {
            if (p->error() != before) messages.add(MessageLevel::Error, p->error());
        } else {
            messages.add(MessageLevel::Info, p->desc().label + ": shaders reloaded");
        }
    }
}

}  // namespace relief::viewer
