// One light, Blinn-Phong (or classic Phong) shading, the model every technique shares (seed 5.5.1):
// diffuse = max(N.L, 0); specular from the half vector (Blinn-Phong) or the reflected vector (Phong).
#include "shared_layout.h"
#include "albedo.glsl"

vec3 light_direction_at(vec3 world_position) {
    return frame.light_vector.w == 0.0 ? normalize(frame.light_vector.xyz)
                                       : normalize(frame.light_vector.xyz - world_position);
}

// Unit vector from world_position towards the eye (the same everywhere for an orthographic camera).
vec3 view_direction_at(vec3 world_position) {
    return frame.camera_position.w == 0.0 ? normalize(frame.camera_position.xyz)
                                          : normalize(frame.camera_position.xyz - world_position);
}

// n: unit shading normal, world space. `shadow` scales the direct term (1 = lit), for self-shadowing techniques.
vec3 shade(vec3 n, vec3 world_position, vec3 albedo, float shadow) {
    vec3 l = light_direction_at(world_position);
    vec3 v = view_direction_at(world_position);
    float ndotl = max(dot(n, l), 0.0);
    float spec = 0.0;
    if (ndotl > 0.0) {
        if (frame.material.z > 0.5) {
            spec = pow(max(dot(reflect(-l, n), v), 0.0), frame.material.y);
        } else {
            spec = pow(max(dot(n, normalize(l + v)), 0.0), frame.material.y);
        }
    }
    vec3 direct = frame.light_color.rgb * (albedo * ndotl + vec3(frame.material.x * spec));
    return frame.ambient.rgb * albedo + shadow * direct;
}
