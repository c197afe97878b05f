#version 450 core
// Test-only (tests/bake/test_bake_render.cpp): passes the unnormalised tangent frame to the fragment shader.
#include "shaders/common/shared_layout.h"

layout(location = RELIEF_ATTR_POSITION) in vec3 in_position;
layout(location = RELIEF_ATTR_NORMAL) in vec3 in_normal;
layout(location = RELIEF_ATTR_UV) in vec2 in_uv;
layout(location = RELIEF_ATTR_TANGENT) in vec4 in_tangent;
layout(location = 0) uniform mat4 u_view_projection;

out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_uv;

void main() {
    v_normal = in_normal;
    v_tangent = in_tangent;
    v_uv = in_uv;
    gl_Position = u_view_projection * vec4(in_position, 1.0);
}
