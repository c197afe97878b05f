// SPDX-License-Identifier: MIT
#include "renderer/scene.h"

#include <glm/gtc/matrix_transform.hpp>

namespace relief::renderer {

glm::mat4 Camera::view() const { return glm::lookAt(position, target, up); }
glm::mat4 Camera::projection(float aspect) const {
    if (orthographic) {
        const float h = ortho_half_height, w = h * aspect;
        return glm::ortho(-w, w, -h, h, -far_plane, far_plane);
    }
    return glm::perspective(glm::radians(fov_y_degrees), aspect, near_plane, far_plane);
}

SceneView builtin_view(const std::string& mesh_name) {
    SceneView v;
    if (mesh_name == "plane") {
        v.camera.position = glm::vec3(0.0f, 1.7f, 2.0f);
        v.camera.target = glm::vec3(0.0f, -0.1f, 0.0f);
        v.light.direction = glm::normalize(glm::vec3(-0.8f, 0.35f, 0.3f));
    } else if (mesh_name == "cube") {
        v.camera.position = glm::vec3(2.2f, 1.8f, 2.6f);
        v.light.direction = glm::normalize(glm::vec3(-0.4f, 0.7f, 0.6f));
    } else if (mesh_name == "torus") {
        v.camera.position = glm::vec3(0.0f, 1.9f, 2.6f);
    }
    return v;
}

shader::FrameUniforms make_frame_uniforms(const SceneView& view, int width, int height) {
    shader::FrameUniforms f{};
    f.view = view.camera.view();
    f.projection = view.camera.projection(float(width) / float(height));
    f.view_projection = f.projection * f.view;
    // Orthographic: the eye is at infinity; w = 0 and xyz is the unit direction towards it (as light_vector).
    f.camera_position = view.camera.orthographic ? glm::vec4(glm::normalize(view.camera.position - view.camera.target), 0.0f)
                                                 : glm::vec4(view.camera.position, 1.0f);
    f.light_vector = view.light.is_point ? glm::vec4(view.light.position, 1.0f)
                                         : glm::vec4(glm::normalize(view.light.direction), 0.0f);
    f.light_color = glm::vec4(view.light.color * view.light.intensity, 0.0f);
    f.ambient = glm::vec4(view.light.ambient, 0.0f);
    f.material = glm::vec4(view.material.specular, view.material.shininess, view.material.phong_specular ? 1.0f : 0.0f, 0.0f);
    f.viewport = glm::vec4(float(width), float(height), 0.0f, 0.0f);
    return f;
}

shader::ObjectUniforms make_object_uniforms(const SceneView& view, bool has_albedo_map) {
    shader::ObjectUniforms o{};
    o.model = view.model;
    o.normal_matrix = glm::transpose(glm::inverse(view.model));
    o.base_color = glm::vec4(view.material.base_color, 1.0f);
    o.maps = glm::vec4(has_albedo_map ? 1.0f : 0.0f, 0.0f, 0.0f, 0.0f);
    return o;
}

SceneUniforms::SceneUniforms() : frame_(gl::create_buffer("FrameUniforms")), object_(gl::create_buffer("ObjectUniforms")) {
    glNamedBufferStorage(frame_.id(), sizeof(shader::FrameUniforms), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferStorage(object_.id(), sizeof(shader::ObjectUniforms), nullptr, GL_DYNAMIC_STORAGE_BIT);
}

void SceneUniforms::upload(const shader::FrameUniforms& frame, const shader::ObjectUniforms& object) const {
    glNamedBufferSubData(frame_.id(), 0, sizeof(frame), &frame);
    glNamedBufferSubData(object_.id(), 0, sizeof(object), &object);
}

void SceneUniforms::bind() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, RELIEF_UBO_FRAME, frame_.id());
    glBindBufferBase(GL_UNIFORM_BUFFER, RELIEF_UBO_OBJECT, object_.id());
}

}  // namespace relief::renderer
