#version 450 core
// Tessellation control: uniform level, or adaptive by screen-space edge length. Each edge's level depends
// only on that edge's two end points (symmetric), so the two patches sharing an edge agree: crack-free.
#include "common/shared_layout.h"

layout(vertices = 3) out;

in PatchData {
    vec3 world_position;
    vec3 normal;
    vec3 displacement_normal;
    vec2 uv;
    vec3 seam;
} tc_in[];

out PatchVertex {
    vec3 world_position;
    vec3 normal;
    vec3 displacement_normal;
    vec2 uv;
    vec3 seam;
} tc_out[];

#ifndef TESS_ADAPTIVE
#define TESS_ADAPTIVE 0  // 0 uniform, 1 screen-space edge length
#endif
uniform float u_tess_level;      // uniform level
uniform float u_tess_edge_pixels;// adaptive: target edge length in pixels
uniform float u_tess_max_level;

vec2 to_screen(vec3 world) {
    vec4 clip = frame.view_projection * vec4(world, 1.0);
    return (clip.xy / max(clip.w, 1e-4)) * 0.5 * frame.viewport.xy;
}

float edge_level(vec3 a, vec3 b) {
#if TESS_ADAPTIVE == 0
    return clamp(u_tess_level, 1.0, 64.0);
#else
    float len = distance(to_screen(a), to_screen(b));  // symmetric in a and b
    return clamp(ceil(len / max(u_tess_edge_pixels, 1.0)), 1.0, u_tess_max_level);
#endif
}

void main() {
    tc_out[gl_InvocationID].world_position = tc_in[gl_InvocationID].world_position;
    tc_out[gl_InvocationID].normal = tc_in[gl_InvocationID].normal;
    tc_out[gl_InvocationID].uv = tc_in[gl_InvocationID].uv;
    tc_out[gl_InvocationID].displacement_normal = tc_in[gl_InvocationID].displacement_normal;
    tc_out[gl_InvocationID].seam = tc_in[gl_InvocationID].seam;
    if (gl_InvocationID == 0) {
        // Outer level i is the edge opposite vertex i.
        float e0 = edge_level(tc_in[1].world_position, tc_in[2].world_position);
        float e1 = edge_level(tc_in[2].world_position, tc_in[0].world_position);
        float e2 = edge_level(tc_in[0].world_position, tc_in[1].world_position);
        gl_TessLevelOuter[0] = e0;
        gl_TessLevelOuter[1] = e1;
        gl_TessLevelOuter[2] = e2;
        gl_TessLevelInner[0] = max(e0, max(e1, e2));
    }
}
