// SPDX-License-Identifier: MIT
#include "app/viewer/bake_jobs.h"

#include "core/error.h"
#include "maps/normal_encoding.h"
#include "mesh/isolated_load.h"
#include "mesh/mesh_io.h"

#include <algorithm>

namespace relief::viewer {

std::string check_bake_request(const BakeRequest& request, const mesh::Mesh& low) {
    if (low.indices.empty()) return "bake: the current mesh has no triangles";
    if (request.kind == BakeKind::HeightFromModel) {
        try {
            check_value(*find_param(bake::height_bake_params(), "resolution"), request.height_resolution);
        } catch (const Error& e) {
            return std::string("bake: ") + e.what();
        }
        return "";
    }
    if (request.high_path.empty()) return "bake: no high-poly model: type its path (or drop it on the window with 'drop sets the high-poly' ticked)";
    if (!low.has_uvs) {
        return "bake: the current mesh" + (low.name.empty() ? std::string() : " (" + low.name + ")") +
               " has no UVs: load a low-poly with a UV layout to bake onto";
    }
    try {
        bake::check_map_bake_settings(request.settings);  // the declared ranges (bake/map_baker.h), as the CLI's
    } catch (const Error& e) {
        return std::string("bake: ") + e.what();
    }
    return "";
}

BakeOutput run_bake(const BakeRequest& request, const mesh::Mesh& low, JobControl& control) {
    const auto check = [&control] {
        if (control.cancelled()) throw Cancelled{};
    };
    check();
    if (const std::string problem = check_bake_request(request, low); !problem.empty()) throw Error(problem);
    BakeOutput out;
    out.kind = request.kind;
    if (request.kind == BakeKind::HeightFromModel) {
        out.height_view = bake::fit_height_view(low, request.height_direction, request.height_resolution);
        check();
        control.set_progress(0.1f);
        out.height = bake::ray_cast_height_map(low, out.height_view);  // no progress inside: fast (rays in parallel)
        control.set_progress(1.0f);
        check();
        return out;
    }
    out.high_path = request.high_path;
    out.normal_space = request.settings.normal_space;
    const mesh::LoadedMesh high = mesh::load_mesh_isolated(request.high_path, request.load_options, request.mesh_loader);  // throws "path: problem"
    out.high_summary = high.report.summary();
    check();
    control.set_progress(0.05f);
    bake::MapBakeSettings s = request.settings;
    s.cage = nullptr;
    s.bake_normals = true;
    s.progress = [&control](double f) { control.set_progress(0.05f + 0.95f * float(f)); };
    // Cancel: bake_maps polls this between bands of rows and then throws Cancelled; nothing is kept.
    s.cancelled = [&control] { return control.cancelled(); };
    out.normals = bake::bake_maps(low, high.mesh, s);  // throws Cancelled once asked to stop
    check();
    return out;
}

maps::ImageF encoded_normals(const maps::ImageF& normals) {
    maps::ImageF out(normals.width, normals.height, 3);
    for (int y = 0; y < normals.height; ++y)
        for (int x = 0; x < normals.width; ++x)
            for (int c = 0; c < 3; ++c) out.at(x, y, c) = float(maps::encode_normal_component(normals.at(x, y, c))) / 255.0f;
    return out;
}

maps::Image8 encoded_normals8(const maps::ImageF& normals) {
    maps::Image8 out(normals.width, normals.height, 3);
    for (int y = 0; y < normals.height; ++y)
        for (int x = 0; x < normals.width; ++x)
            for (int c = 0; c < 3; ++c) out.at(x, y, c) = maps::encode_normal_component(normals.at(x, y, c));
    return out;
}

maps::ImageF height_with_neutral_misses(const bake::HeightMap& map) {
    maps::ImageF h = map.height;
    const float neutral = float(bake::neutral_level(16)) / 65535.0f;
    for (size_t i = 0; i < h.pixels.size(); ++i)
        if (!map.hit.pixels[i]) h.pixels[i] = neutral;
    return h;
}

}  // namespace relief::viewer
