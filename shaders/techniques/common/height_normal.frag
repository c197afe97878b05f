#version 450 core
// Fragment stage of the displacement techniques (vertex, geometry, tessellation): the geometry is already
// displaced; the shading normal is that of the displaced surface, from the height map's gradient and the uv
// frame of the undisplaced surface (base_position).
#include "common/lighting.glsl"
#include "techniques/common/surface.glsl"
#include "techniques/common/uv_frame.glsl"
#include "techniques/common/output.glsl"

in DisplacedData {
    vec3 world_position;   // displaced
    vec3 base_position;    // before displacement
    vec3 normal;           // undisplaced surface normal
    vec2 uv;
} fs_in;

void main() {
    vec3 n = normalize(fs_in.normal);
    vec3 dpdu, dpdv;
    uv_frame(fs_in.base_position, fs_in.uv, dpdu, dpdv);
    vec3 m = displaced_normal(n, dpdu, dpdv, height_gradient(fs_in.uv));
    if (!gl_FrontFacing) m = -m;
    write_color(shade(m, fs_in.world_position, surface_albedo(fs_in.uv), 1.0), fs_in.uv);
}
