#version 450 core
// Object-space normal mapping: the map stores the object-space normal itself (one texel per point of the
// whole uv range, no tiling), turned to world space by the normal matrix. No tangents; tied to this mesh.
#include "common/lighting.glsl"
#include "techniques/common/surface.glsl"
#include "techniques/common/output.glsl"
#include "techniques/common/mesh_varyings.glsl"

void main() {
    vec3 no = decode_normal(texture(object_normal_map, fs_in.uv / u_uv_tiles).rgb);
    vec3 m = normalize(mat3(object.normal_matrix) * no);
    write_color(shade(m, fs_in.world_position, surface_albedo(fs_in.uv), 1.0), fs_in.uv);
}
