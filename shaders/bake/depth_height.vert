#version 450 core
// Height Maker, depth-buffer method (SEED-NOTES 3.4.5): an orthographic view of the model.
#include "common/shared_layout.h"

layout(location = RELIEF_ATTR_POSITION) in vec3 in_position;
layout(location = 0) uniform mat4 u_view_projection;

void main() {
    gl_Position = u_view_projection * vec4(in_position, 1.0);
}
