// SPDX-License-Identifier: MIT
// The fetch-count view's colour ramp, shared by the shaders that draw it (techniques/common/parallax_ray.glsl)
// and the C++ that draws its legend (renderer/fetch_view.cpp): C++ #include
// "shaders/techniques/common/fetch_view.h", GLSL #include "techniques/common/fetch_view.h".
#ifdef __cplusplus
#pragma once
#include <glm/glm.hpp>
namespace relief::shader {
using vec3 = glm::vec3;
#define RELIEF_FETCH_FN inline
#else
#define RELIEF_FETCH_FN
#endif

// Reads at which the ramp reaches its last colour (and stays there): POM's default 48 steps at grazing views
// plus the normal's four and a little.
#define RELIEF_FETCH_FULL_SCALE 64

/// The colour of `count` reads, as sRGB values in [0,1]: dark blue (none) through blue, green and yellow to red.
RELIEF_FETCH_FN vec3 fetch_ramp_srgb(float count) {
    float t = 4.0f * count / float(RELIEF_FETCH_FULL_SCALE);
    t = t < 0.0f ? 0.0f : (t > 4.0f ? 4.0f : t);
    vec3 c0 = vec3(0.05f, 0.05f, 0.30f), c1 = vec3(0.10f, 0.45f, 1.00f), c2 = vec3(0.15f, 0.85f, 0.35f);
    vec3 c3 = vec3(1.00f, 0.90f, 0.15f), c4 = vec3(0.95f, 0.15f, 0.10f);
    if (t < 1.0f) return c0 + (c1 - c0) * t;
    if (t < 2.0f) return c1 + (c2 - c1) * (t - 1.0f);
    if (t < 3.0f) return c2 + (c3 - c2) * (t - 2.0f);
    return c3 + (c4 - c3) * (t - 3.0f);
}

#ifdef __cplusplus
}  // namespace relief::shader
#endif
