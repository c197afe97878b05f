// SPDX-License-Identifier: MIT
#pragma once
// The seed's "generating 3D models from height maps" (SEED-NOTES 3.5.3): a height map becomes a triangle
// grid, optionally simplified so that no height sample is further than an error bound from the surface.
#include "core/params.h"
#include "maps/image.h"
#include "mesh/mesh.h"

namespace relief::bake {

struct TerrainSettings {
    float width = 2.0f;         ///< world size along X of the whole map; Z follows the image aspect
    float height_scale = 0.25f; ///< world height of h = 1 (h = 0 lies at y = 0)
    float max_error = 0.0f;     ///< > 0: simplify; the largest vertical distance allowed between any
                                ///< height sample and the mesh, in world units
};

/// `relief bake terrain`'s settings, declared once (its flags and --help), defaults from TerrainSettings:
/// width, height-scale, max-error.
std::vector<ParamSpec> terrain_params();
void apply_terrain_values(const ParamValues& values, TerrainSettings& settings);

struct TerrainReport {
    size_t dense_triangles = 0;  ///< 2*(W-1)*(H-1)
    size_t triangles = 0;
    float max_error = 0.0f;      ///< measured over every sample (0 for the dense grid)
};

/// Pixel (x,y) becomes the vertex at X = (x/(W-1) - 0.5)*width, Z = (y/(H-1) - 0.5)*depth (row 0 at -Z,
/// so the map reads like the plane primitive from above), Y = h*height_scale; u = x/(W-1), v = 1 - y/(H-1).
/// Normals come from the height field's central differences, tangents from mesh::compute_tangents.
/// Simplification: a quadtree of rectangles, each a fan around its centre over the grid vertices on its
/// border (so neighbours of different sizes share every edge vertex: no cracks), split until every
/// sample inside is within max_error. Throws relief::Error for a map smaller than 2x2 or not 1 channel.
mesh::Mesh terrain_from_height(const maps::ImageF& height, const TerrainSettings& settings, TerrainReport* report = nullptr);

}  // namespace relief::bake
