#version 450 core
// Bump mapping in the surface-gradient formulation (Mikkelsen 2020, after Mikkelsen 2010): the height's
// screen-space derivatives and the position's give the surface gradient of h, and n' = normalize(n - s*grad).
// No stored tangents; works on any UV layout, mirrored included.
#include "common/lighting.glsl"
#include "techniques/common/surface.glsl"
#include "techniques/common/output.glsl"
#include "techniques/common/mesh_varyings.glsl"

uniform float u_bump_strength;

void main() {
    vec3 n = normalize(fs_in.normal);
    vec3 p = fs_in.world_position;
    vec3 sigma_x = dFdx(p), sigma_y = dFdy(p);
    vec3 r1 = cross(sigma_y, n), r2 = cross(n, sigma_x);
    float det = dot(sigma_x, r1);
    // dh/dx and dh/dy on screen from the uv gradient (smoother than dFdx(h) over 2x2 quads).
    vec2 g = height_gradient(fs_in.uv);
    float dhdx = dot(g, dFdx(fs_in.uv)), dhdy = dot(g, dFdy(fs_in.uv));
    vec3 surf_grad = abs(det) > 1e-20 ? sign(det) * (dhdx * r1 + dhdy * r2) / abs(det) : vec3(0.0);
    vec3 m = normalize(n - u_bump_strength * u_height_scale * surf_grad);
    write_color(shade(m, p, surface_albedo(fs_in.uv), 1.0), fs_in.uv);
}
