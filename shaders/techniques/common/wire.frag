#version 450 core
// The wire pass's fragment stage (techniques/common/wire.glsl): the edges of the generated triangles in the
// wire colour, nothing inside them.
#include "techniques/common/wire.glsl"
#include "techniques/common/output.glsl"

void main() {
    if (!on_wire_edge()) discard;
    write_color(vec3(0.0), wire_in.uv);  // u_wire_color (output.glsl)
}
