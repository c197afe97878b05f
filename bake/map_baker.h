// SPDX-License-Identifier: MIT
#pragma once
// High-poly -> low-poly baking (SEED-NOTES 5.4.4): for every texel of the low-poly's UV layout a ray
// leaves the low-poly surface along its interpolated normal (or runs from an explicit cage towards the
// low-poly) and the high-poly's interpolated vertex normal at the hit is stored, in the low-poly's
// tangent space (mesh::compute_tangents, the basis the renderer uses) or in object space. Also bakes
// height (signed distance along the ray) and ambient occlusion. CPU only: Embree 3 + TBB.
//
// Tangent-space convention (MikkTSpace's "per-pixel" form; the shader must do the same): at a point,
// N and T are the barycentric interpolations of the vertex normal and tangent.xyz WITHOUT normalising,
// B = tangent.w * cross(N, T), and a tangent-space normal t decodes as normalize(t.x*T + t.y*B + t.z*N).
// The baker stores t = normalize(inverse([T B N]) * n_high), which that decode inverts exactly.
#include "core/cancel.h"
#include "core/error.h"
#include "core/params.h"
#include "maps/image.h"
#include "maps/operations.h"
#include "mesh/mesh.h"

#include <functional>
#include <string>
#include <vector>

namespace relief::bake {

enum class NormalSpace { Tangent, Object };

/// Without a cage: Nearest searches both ways from the low-poly point P (up to front along +N, up to back
/// along -N) and keeps the hit nearest to P: one ray from P - back*N to P + front*N whose traversal keeps
/// the hit nearest to P (RayScene::intersect_nearest_to_pivot); Outermost casts one ray from P + front*N
/// inwards over front + back and keeps the first hit (Blender's and xNormal's convention: it prefers outer
/// surfaces where two layers are in reach). Both trace one ray per sample.
enum class RayMode { Nearest, Outermost };

struct MapBakeSettings {
    int width = 1024;
    int height = 1024;
    int samples_per_texel = 1;   ///< 1, 4 or 16 (a 1x1, 2x2 or 4x4 grid inside the texel)
    float front_distance = 0.0f; ///< how far rays reach outside the low-poly; <= 0: 5% of its bounds' diagonal
    float back_distance = 0.0f;  ///< how far inside; <= 0: same as the front distance
    const mesh::Mesh* cage = nullptr;  ///< same topology as the low-poly: rays run from cage to low-poly, then on by back_distance
    NormalSpace normal_space = NormalSpace::Tangent;
    RayMode ray_mode = RayMode::Nearest;
    bool bake_normals = true;
    bool bake_height = false;
    bool bake_ambient_occlusion = false;
    bool bake_curvature = false;  ///< the high-poly's mean curvature at the hits (MapBakeResult::curvature)
    int ao_rays = 16;            ///< per texel, cosine-distributed around the high-poly normal
    float ao_distance = 0.0f;    ///< <= 0: 10% of the high-poly's bounds' diagonal
    int dilation = 4;            ///< texels of gutter filled around each UV island
    /// Called with the finished fraction in [0,1], at most ~100 times, serialised (from worker threads).
    std::function<void(double)> progress;
    /// Polled between rows (from worker threads); once it returns true the bake stops and bake_maps throws
    /// Cancelled, writing nothing. Lets a viewer's Cancel button stop a long bake.
    std::function<bool()> cancelled;
};

/// The settings a user chooses, declared once (core/params.h): `relief bake normals` makes its flags and
/// --help from them, the viewer's Bake panel its widgets, and bake_maps checks settings against them.
/// Keys: size (square side), samples, front, back, space, rays, dilation, ao-rays, ao-distance.
std::vector<ParamSpec> map_bake_params();
/// Throws relief::Error naming the parameter ("samples: must be 1, 4 or 16, not '3'") for settings outside
/// the declarations (width and height are each checked as `size`).
void check_map_bake_settings(const MapBakeSettings& settings);
/// The declared settings of `settings` as values (owner "bake"); check_map_bake_settings first.
ParamValues map_bake_values(const MapBakeSettings& settings);
/// Writes the values of map_bake_params() into `settings` (size sets width and height); the rest is kept.
void apply_map_bake_values(const ParamValues& values, MapBakeSettings& settings);

/// `--bits` of every baked map file, declared once for all bake modes: auto (the format's default for the
/// map: 16-bit heights and 8-bit normals, AO and masks in PNG/TIFF, float in EXR), 8 or 16 (PNG, TIFF),
/// 16 = half (EXR) or 32 = float (TIFF, EXR). A depth a format cannot hold is refused, never ignored.
ParamSpec bake_bits_param();
/// The chosen bits: 0 for auto, else 8, 16 or 32.
int bake_bits(const ParamValues& values);

/// What `relief bake normals` does with the maps it baked, declared like the bake settings (flags, --help):
/// bits (bake_bits_param), green (the normal map's green convention, written into the file as its tag),
/// max-miss (the share of the UV area, in percent, that may miss the high-poly before the bake fails),
/// keep-partial (write the maps of a bake over max-miss anyway).
struct MapOutputSettings {
    int bits = 0;  ///< 0: auto
    maps::GreenAxis green = maps::GreenAxis::OpenGL;
    double max_miss_percent = 1.0;
    bool keep_partial = false;
    float curvature_radius =
        0.0f;  ///< --curvature-out's full scale (world units); <= 0: the map's own largest curvature
};
std::vector<ParamSpec> map_output_params();
void apply_map_output_values(const ParamValues& values, MapOutputSettings& settings);

/// A cage ray further than this from the low-poly normal at its texel (a skewed cage, or one that dips inside
/// the low-poly) is reported: MapBakeReport::cage_divergent_texels and a warning with the share of the UV area.
inline constexpr float kCageDivergenceDegrees = 60.0f;

struct MapBakeReport {
    int width = 0, height = 0;
    size_t texels_covered = 0;      ///< texels of the UV layout (conservative coverage)
    size_t texels_missed = 0;       ///< covered texels where no sample hit the high-poly
    double missed_share = 0.0;      ///< texels_missed / texels_covered (the share of the UV area)
    size_t overlapping_texels = 0;  ///< texel centres inside two or more UV triangles
    size_t zero_area_uv_triangles = 0;
    size_t hard_edges = 0;          ///< low-poly edges whose two sides have different normals
    /// Texels where a cage ray runs more than kCageDivergenceDegrees from the low-poly normal (warned about).
    size_t cage_divergent_texels = 0;
    /// Texels where a cage ray starts inside the high-poly (its first hit is a back face): the cage crosses
    /// the high-poly there (warned about with the share of the UV area).
    size_t cage_crossing_texels = 0;
    size_t rays = 0;
    float front_distance = 0.0f, back_distance = 0.0f;
    double bvh_build_seconds = 0.0;
    double bake_seconds = 0.0;      ///< rasterisation + rays + dilation, without the BVH build
    // Where bake_seconds goes (wall seconds): the UV layout (tangents, rasterisation, edge checks), the rays
    // with their shading, and the gutter dilation. The remainder is allocating the maps.
    double layout_seconds = 0.0, trace_seconds = 0.0, dilate_seconds = 0.0;
    std::vector<std::string> warnings;
    double rays_per_second() const { return bake_seconds > 0.0 ? double(rays) / bake_seconds : 0.0; }
    std::string summary() const;  ///< a few lines for the CLI
};

struct MapBakeResult {
    maps::ImageF normal;     ///< 3 channels in [-1,1]; flat (0,0,1) (tangent) or the low-poly normal (object) where missed
    maps::ImageF height;     ///< 1 channel: signed distance from the low-poly to the hit along the ray (+ = outside); empty unless bake_height
    maps::ImageF ambient_occlusion;  ///< 1 channel: 1 = open, 0 = fully occluded; empty unless bake_ambient_occlusion
    /// 1 channel: the high-poly's mean curvature at the hit (1/world units; + convex, - concave, 0 where missed),
    /// from its vertex curvatures (high_poly_vertex_curvature) interpolated; empty unless bake_curvature.
    maps::ImageF curvature;
    maps::Image8 coverage;   ///< 255 where the texel is part of the UV layout
    maps::Image8 miss_mask;  ///< 255 where a covered texel missed the high-poly
    MapBakeReport report;
};

/// The baked normals as a map to save (maps::save_map): [-1,1] with green flipped for DirectX, tagged with
/// its convention, so the file says how to read it.
maps::Map baked_normal_map(const MapBakeResult& result, maps::GreenAxis green);
/// A baked height (signed distance along the ray) in [0,1], as `relief bake --height-out` and the viewer save it:
/// h = (d + back) / (front + back).
maps::ImageF normalised_bake_height(const MapBakeResult& result);

/// Per vertex of `mesh`, its mean curvature estimated from the normals along its triangles' edges: the mean of
/// (n_j - n_i).(p_j - p_i) / |p_j - p_i|^2 over the edges at vertex i (zero-length edges skipped). Exact for a
/// sphere of radius R with its true normals (1/R at every vertex), 0 for a plane; + convex (normals spreading).
std::vector<float> high_poly_vertex_curvature(const mesh::Mesh& mesh);
/// The baked curvature as a map to save: c = 0.5 + 0.5 * clamp(curvature * radius, -1, 1) (0.5 flat, brighter
/// convex, as `relief gen curvature`); radius <= 0: the largest |curvature| in the map is full scale.
maps::Map baked_curvature_map(const MapBakeResult& result, float radius);
/// True when the bake missed more of the UV area than `max_miss_percent` allows.
bool missed_too_much(const MapBakeReport& report, double max_miss_percent);

/// Bakes `high` onto `low`'s UV layout. `low` needs UVs (and gets tangents from mesh::compute_tangents on
/// a copy, so its own tangents are ignored). Throws relief::Error for a low-poly without UVs or with no
/// UV area, a cage whose topology differs, empty meshes, and settings out of range.
MapBakeResult bake_maps(const mesh::Mesh& low, const mesh::Mesh& high, const MapBakeSettings& settings);

/// Fills up to `iterations` texels of gutter around the valid texels (nonzero in `valid`): each pass gives
/// every invalid texel with a valid 8-neighbour the value of the nearest valid texel (Euclidean, propagated
/// ring by ring from the neighbours' sources), copied, never a mean: no blur along island borders and no line
/// of a third value where two islands' gutters meet. `valid` is updated (255 for filled texels).
void dilate(maps::ImageF& image, maps::Image8& valid, int iterations);

/// Tangent-space normal (the convention above) of object-space `n` at a point whose interpolated,
/// unnormalised normal, tangent and handedness are N, T, w.
glm::vec3 to_tangent_space(glm::vec3 n, glm::vec3 N, glm::vec3 T, float w);
/// The decode the shader does: normalize(t.x*T + t.y*B + t.z*N), B = w*cross(N, T).
glm::vec3 from_tangent_space(glm::vec3 t, glm::vec3 N, glm::vec3 T, float w);

}  // namespace relief::bake
