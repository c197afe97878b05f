// SPDX-License-Identifier: MIT
#pragma once
// The Bake panel's jobs, GL-free (they run on a BackgroundJob thread): a high-poly -> low-poly bake
// (bake::bake_maps: tangent- or object-space normals, optionally height) and the seed's Height Maker on the
// current model (bake::fit_height_view + ray_cast_height_map). Plus the conversions of their results into the
// forms the viewer's map slots hold.
#include "app/viewer/background_job.h"
#include "bake/height_from_model.h"
#include "bake/map_baker.h"
#include "mesh/mesh_io.h"

#include <memory>
#include <string>
#include <vector>

namespace relief::viewer {

enum class BakeKind { Normals, HeightFromModel };

/// What the panel's Bake buttons start; the panel edits one of these.
struct BakeRequest {
    BakeKind kind = BakeKind::Normals;
    std::string high_path;               ///< Normals: the high-poly model file
    std::string mesh_loader;             ///< loads high_path in a child process (ViewerOptions::mesh_loader); empty: here
    mesh::MeshLoadOptions load_options;
    bake::MapBakeSettings settings = default_bake_settings();  ///< Normals: size, samples, distances, rays, space, height
    int height_resolution = 512;         ///< HeightFromModel: image side
    glm::vec3 height_direction{0, -1, 0};  ///< HeightFromModel: view direction (from above by default)

    static bake::MapBakeSettings default_bake_settings() {
        bake::MapBakeSettings s;
        s.width = s.height = 512;  // the CLI's 1024 takes seconds on 2 cores; a viewer bake should come back soon
        return s;
    }
};

struct BakeOutput {
    BakeKind kind = BakeKind::Normals;
    bake::NormalSpace normal_space = bake::NormalSpace::Tangent;
    std::string low_name;            ///< the scene mesh it was made from (the viewer's name or path for it)
    std::string high_path;
    std::string high_summary;        ///< the high-poly's load report
    bake::MapBakeResult normals;     ///< Normals
    bake::HeightMap height;          ///< HeightFromModel
    bake::HeightView height_view;
};

/// Checks what can be checked before any work; returns the problem as one line, or "" if fine.
std::string check_bake_request(const BakeRequest& request, const mesh::Mesh& low);

/// Runs the request on `low` (the scene mesh; the model for HeightFromModel). Reports progress to `control`
/// and ends with Cancelled once it asked to stop; throws relief::Error for a missing or broken
/// high-poly, a low-poly without UVs and settings out of range.
BakeOutput run_bake(const BakeRequest& request, const mesh::Mesh& low, JobControl& control);

/// A tangent-space bake's normals ([-1,1]) as the viewer's normal slots hold them: the 8-bit codes of
/// maps/normal_encoding.h over 255 (what loading the saved PNG gives).
maps::ImageF encoded_normals(const maps::ImageF& normals);
maps::Image8 encoded_normals8(const maps::ImageF& normals);
/// A baked height (signed distance along the ray) in [0,1] as the CLI saves it: (d + back)/(front + back).
using bake::normalised_bake_height;
/// A Height Maker map with misses at the seed's neutral level (as `relief bake height --method rays`).
maps::ImageF height_with_neutral_misses(const bake::HeightMap& map);

}  // namespace relief::viewer
