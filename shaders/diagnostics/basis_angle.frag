#version 450 core
// The angle between the two interpolated tangent frames, in degrees, into the second (float) attachment;
// alpha 1 in the first marks coverage. Each tangent is projected onto the plane of the interpolated normal;
// the angle is the larger of the tangents' and the bitangents' (B = w * cross(N, T)): a flipped handedness
// reads 180 degrees.
in BasisData {
    vec3 normal;
    vec4 tangent_a;
    vec4 tangent_b;
} fs_in;

layout(location = 0) out vec4 out_color;
layout(location = 1) out vec2 out_angle;

float angle_between(vec3 a, vec3 b) { return acos(clamp(dot(a, b), -1.0, 1.0)); }

void main() {
    vec3 n = normalize(fs_in.normal);
    vec3 ta = normalize(fs_in.tangent_a.xyz - n * dot(n, fs_in.tangent_a.xyz));
    vec3 tb = normalize(fs_in.tangent_b.xyz - n * dot(n, fs_in.tangent_b.xyz));
    vec3 ba = (fs_in.tangent_a.w < 0.0 ? -1.0 : 1.0) * cross(n, ta);
    vec3 bb = (fs_in.tangent_b.w < 0.0 ? -1.0 : 1.0) * cross(n, tb);
    out_angle = vec2(degrees(max(angle_between(ta, tb), angle_between(ba, bb))), 1.0);
    out_color = vec4(0.0, 0.0, 0.0, 1.0);
}
