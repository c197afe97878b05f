#version 450 core
// The ground truth's shadow pass: the displaced mesh from the light (renderer/techniques/truth/truth.cpp).
#include "common/shared_layout.h"

layout(location = RELIEF_ATTR_POSITION) in vec3 in_position;

uniform mat4 u_light_matrix;  // world -> the shadow map's clip space

void main() { gl_Position = u_light_matrix * (object.model * vec4(in_position, 1.0)); }
