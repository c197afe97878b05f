// SPDX-License-Identifier: MIT
// THE height convention of Relief, stated once and used by every technique and by the ground truth
// (C++: #include "shaders/common/height_convention.h"; GLSL: #include "common/height_convention.h").
//
//   heights h in [0,1]; the displaced surface is  p' = p + n * s * (h - 1)
//
// so the polygon is the TOP of the relief (h = 1 lies on the mesh, h = 0 lies depth s below it), which is
// what the parallax family assumes when it marches down from the polygon. s is the height scale in world
// units (SceneView::height_scale, GLSL u_height_scale). "Depth" below the polygon is d = 1 - h.
#ifdef __cplusplus
#pragma once
#include <glm/glm.hpp>
namespace relief::shader {
using vec3 = glm::vec3;
#define RELIEF_FN inline
#else
#define RELIEF_FN
#endif

/// The displaced position of surface point p with unit normal n, height h and height scale s.
RELIEF_FN vec3 displace_point(vec3 p, vec3 n, float h, float s) { return p + n * (s * (h - 1.0f)); }

#ifdef __cplusplus
}  // namespace relief::shader
#endif
