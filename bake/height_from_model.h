// SPDX-License-Identifier: MIT
#pragma once
// The seed's Height Maker (SEED-NOTES 3.4.4, 3.4.5, 4): a height map of a model seen orthographically from
// any direction, auto-fitted to its bounds like the seed's FitModelFromAbove. Two methods share one view
// and one quantiser so they agree: (a) the renderer's depth buffer (renderer/depth_height_map.h) and
// (b) ray casting from a projection plane (here). Heights are h = (far - depth)/(far - near) in [0,1]:
// 1 at the point nearest the viewer, 0 at the farthest; a level is round(h*(levels-1)).
#include "core/params.h"
#include "maps/image.h"
#include "mesh/mesh.h"

#include <glm/glm.hpp>

namespace relief::bake {

inline constexpr int kMinHeightResolution = 16;
inline constexpr int kMaxHeightResolution = 8192;

/// `relief bake height`'s settings, declared once (its flags and --help; the viewer's Height Maker shows
/// `resolution`): resolution (kMinHeightResolution..kMaxHeightResolution, default 512), method (depth: the
/// renderer's depth buffer, rays: ray_cast_height_map), bits (bake_bits_param: auto is 16-bit in PNG/TIFF,
/// float in EXR), ray-distance (0: half the model's depth), neutral (the level written where nothing is hit
/// in 8/16-bit files; -1: neutral_level(bits), the depth method 0).
std::vector<ParamSpec> height_bake_params();

/// An orthographic view: square image of `resolution` pixels covering `extent` world units, centred on
/// `center`, looking along `forward`. Pixel (x,y) (row 0 at the top) looks through
/// center + right*((x+0.5)/N - 0.5)*extent + up*(0.5 - (y+0.5)/N)*extent. Depth is measured along
/// forward from `center`; the model spans [near_depth, far_depth].
struct HeightView {
    glm::vec3 center{0.0f};
    glm::vec3 forward{0, -1, 0}, right{1, 0, 0}, up{0, 0, -1};
    float extent = 1.0f;
    float near_depth = -1.0f, far_depth = 1.0f;
    int resolution = 256;

    glm::vec3 pixel_point(float x, float y) const;  ///< on the plane through center (depth 0)
    glm::mat4 view_matrix() const;                   ///< world -> camera (GL convention, camera looks down -z)
    /// Orthographic projection whose depth range is [near_depth, far_depth] widened by `margin` on both
    /// sides (so the extreme points are not clipped).
    glm::mat4 projection_matrix(float margin) const;
};

/// The seed's FitModelFromAbove for any direction: the image axes are chosen from `direction` (from
/// above, (0,-1,0): right = +X, up = -Z, so the map lies like the plane primitive's UVs), the model is
/// centred, and the larger projected extent fills the image with `padding` (1% in the seed) to spare.
/// Throws relief::Error for a zero direction, an empty mesh or a resolution outside 16..8192.
HeightView fit_height_view(const mesh::Mesh& mesh, glm::vec3 direction = {0, -1, 0}, int resolution = 512,
                           float padding = 0.01f);

/// Heights in [0,1] and which pixels saw the model.
struct HeightMap {
    maps::ImageF height;  ///< 1 channel; 0 where missed
    maps::Image8 hit;     ///< 1 channel; 255 where the model was hit, 0 elsewhere
    size_t hit_count() const;
};

/// Method (b), the seed's ray casting: a projection plane at mid-depth; from each pixel's point a segment
/// from depth mid - ray_distance to mid + ray_distance (ray_distance <= 0: half the model's depth, so the
/// segment spans the model exactly); the first hit gives h = (mid + ray_distance - depth)/(2*ray_distance).
/// Misses stay misses (quantise_height writes the neutral level there). Parallel over rows (TBB).
HeightMap ray_cast_height_map(const mesh::Mesh& mesh, const HeightView& view, float ray_distance = 0.0f);

/// The level of height h at `bits` (8 or 16) per sample: round(h*(2^bits - 1)), clamped.
std::uint32_t height_level(float h, int bits);
/// The seed's neutral level for misses: (2^bits - 1)/2 rounded down (127 at 8 bits, 32767 at 16).
std::uint32_t neutral_level(int bits);
/// Quantises a height map: hits -> height_level, misses -> `miss_level` (neutral_level by default).
maps::Image8 quantise_height8(const HeightMap& map, std::uint32_t miss_level = 127);
maps::Image16 quantise_height16(const HeightMap& map, std::uint32_t miss_level = 32767);

}  // namespace relief::bake
