// SPDX-License-Identifier: MIT
// `relief bake height|normals|terrain`: maps from 3D models and models from maps (bake/, renderer/depth_height_map).
#include "app/commands.h"
#include "bake/height_from_model.h"
#include "bake/map_baker.h"
#include "bake/terrain.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "maps/image_io.h"
#include "maps/normal_encoding.h"
#include "mesh/mesh_io.h"
#include "renderer/depth_height_map.h"
#include "renderer/gl_context.h"

#include <chrono>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <optional>
#include <sstream>

namespace relief::app {

namespace {

std::string extension_of(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

glm::vec3 parse_direction(const std::string& text) {
    glm::vec3 d(0.0f);
    char c1 = 0, c2 = 0;
    std::istringstream in(text);
    if (!(in >> d.x >> c1 >> d.y >> c2 >> d.z) || c1 != ',' || c2 != ',' || !in.eof())
        throw UsageError("--direction: expected X,Y,Z (e.g. 0,-1,0), got '" + text + "'");
    if (!(glm::length(d) > 0.0f)) throw UsageError("--direction: must not be zero");
    return d;
}

/// A text progress bar on stderr.
class ProgressBar {
public:
    explicit ProgressBar(std::string label) : label_(std::move(label)) {}
    void operator()(double fraction) {
        const int width = 40, filled = int(fraction * width + 0.5);
        std::fprintf(stderr, "\r%s [%s%s] %3d%%", label_.c_str(), std::string(size_t(filled), '#').c_str(),
                     std::string(size_t(width - filled), '.').c_str(), int(fraction * 100.0 + 0.5));
        if (fraction >= 1.0) std::fprintf(stderr, "\n");
        std::fflush(stderr);
    }

private:
    std::string label_;
};

mesh::LoadedMesh load_reported(const std::string& role, const std::string& path, const ParsedArgs& args) {
    const auto start = std::chrono::steady_clock::now();
    mesh::MeshLoadOptions options;
    options.allow_files_outside_folder = args.has("allow-outside-files");
    mesh::LoadedMesh m = reading_file(path, [&] { return mesh::load_mesh(path, options); });
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s %s: %s (loaded in %.2f s)\n", role.c_str(), path.c_str(), m.report.summary().c_str(), s);
    return m;
}

int run_height(const ParsedArgs& args) {
    if (args.positionals().size() != 2) throw UsageError("bake height: needs one MODEL file");
    if (!args.has("out")) throw UsageError("--out is required");
    const std::string model = args.positionals()[1], out = args.get("out");
    const std::string method = args.get("method", "depth");
    if (method != "depth" && method != "rays") throw UsageError("--method: unknown method '" + method + "' (valid: depth, rays)");
    const int bits = args.get_int("bits", 8, 8, 16);
    if (bits != 8 && bits != 16) throw UsageError("--bits: must be 8 or 16");
    const int resolution = args.get_int("resolution", 512, bake::kMinHeightResolution, bake::kMaxHeightResolution);
    const glm::vec3 direction = parse_direction(args.get("direction", "0,-1,0"));
    const float ray_distance = float(args.get_double("ray-distance", 0.0, 0.0, 1e9));
    const int miss = args.get_int("neutral", int(bake::neutral_level(bits)), 0, (1 << bits) - 1);
    check_outputs(args, {{"out", {".png"}}}, {model});
    const mesh::LoadedMesh loaded = load_reported("model", model, args);
    const bake::HeightView view = bake::fit_height_view(loaded.mesh, direction, resolution);
    bake::HeightMap map;
    if (method == "depth") {
        auto ctx = renderer::create_headless_context({});
        const renderer::ShaderLibrary shaders{renderer::default_shader_root()};
        map = renderer::render_depth_height_map(shaders, loaded.mesh, view);
    } else {
        map = bake::ray_cast_height_map(loaded.mesh, view, ray_distance);
    }
    // The seed's depth method writes 0 (black) where nothing was drawn; ray casting writes the neutral level.
    const std::uint32_t miss_level = method == "depth" && !args.has("neutral") ? 0u : std::uint32_t(miss);
    if (bits == 8) maps::save_png(out, bake::quantise_height8(map, miss_level));
    else maps::save_png16(out, bake::quantise_height16(map, miss_level));
    std::printf("wrote %s (%dx%d, %d-bit, %s method, %zu pixels hit, extent %.4g, depth %.4g)\n", out.c_str(), resolution,
                resolution, bits, method.c_str(), map.hit_count(), double(view.extent), double(view.far_depth - view.near_depth));
    return 0;
}

maps::Image8 encode_normals(const maps::ImageF& n) {
    maps::Image8 img(n.width, n.height, 3);
    for (size_t i = 0; i < n.pixels.size(); ++i) img.pixels[i] = maps::encode_normal_component(n.pixels[i]);
    return img;
}

maps::Image8 to_gray8(const maps::ImageF& f) { return maps::to_8bit(f); }

int run_normals(const ParsedArgs& args) {
    if (args.positionals().size() != 1) throw UsageError("bake normals: takes no positional arguments (use --low/--high)");
    if (!args.has("low") || !args.has("high")) throw UsageError("--low and --high are required");
    if (!args.has("out") && !args.has("height-out") && !args.has("ao-out"))
        throw UsageError("--out (normal map), --height-out or --ao-out is required");
    bake::MapBakeSettings s;
    const auto [w, h] = args.get_size("size", {1024, 1024}, 16, 8192);
    s.width = w;
    s.height = h;
    s.samples_per_texel = args.get_int("samples", 1, 1, 16);
    if (s.samples_per_texel != 1 && s.samples_per_texel != 4 && s.samples_per_texel != 16)
        throw UsageError("--samples: must be 1, 4 or 16");
    s.front_distance = float(args.get_double("front", 0.0, 0.0, 1e9));
    s.back_distance = float(args.get_double("back", 0.0, 0.0, 1e9));
    s.dilation = args.get_int("dilation", 4, 0, 256);
    s.ao_rays = args.get_int("ao-rays", 16, 1, 1024);
    s.ao_distance = float(args.get_double("ao-distance", 0.0, 0.0, 1e9));
    const std::string space = args.get("space", "tangent");
    if (space != "tangent" && space != "object") throw UsageError("--space: unknown space '" + space + "' (valid: tangent, object)");
    s.normal_space = space == "tangent" ? bake::NormalSpace::Tangent : bake::NormalSpace::Object;
    const std::string rays = args.get("rays", "nearest");
    if (rays != "nearest" && rays != "outermost") throw UsageError("--rays: unknown mode '" + rays + "' (valid: nearest, outermost)");
    s.ray_mode = rays == "nearest" ? bake::RayMode::Nearest : bake::RayMode::Outermost;
    s.bake_normals = args.has("out");
    s.bake_height = args.has("height-out");
    s.bake_ambient_occlusion = args.has("ao-out");
    check_outputs(args, {{"out", {".png"}}, {"height-out", {".png"}}, {"ao-out", {".png"}}, {"mask-out", {".png"}}},
                  {args.get("low"), args.get("high"), args.get("cage")});

    const mesh::LoadedMesh low = load_reported("low-poly", args.get("low"), args);
    mesh::require_uvs(low, args.get("low"), "baking onto its UV layout");
    const mesh::LoadedMesh high = load_reported("high-poly", args.get("high"), args);
    std::optional<mesh::LoadedMesh> cage;
    if (args.has("cage")) {
        cage = load_reported("cage", args.get("cage"), args);
        s.cage = &cage->mesh;
    }
    ProgressBar bar("bake");
    s.progress = [&bar](double f) { bar(f); };
    bake::MapBakeResult r = bake::bake_maps(low.mesh, high.mesh, s);
    std::printf("%s\n", r.report.summary().c_str());
    // Several outputs, one decision: all are written to temporaries and renamed only when every one is complete.
    AtomicFileSet outputs;
    if (args.has("out")) outputs.add(args.get("out"), [&](const std::string& t) { maps::save_png(t, encode_normals(r.normal)); });
    if (args.has("height-out")) {
        // h = (d + back)/(front + back): 0 at the back distance, 1 at the front distance.
        const float front = r.report.front_distance, back = r.report.back_distance;
        outputs.add(args.get("height-out"), [&r, front, back](const std::string& t) {
            maps::ImageF hn = r.height;
            for (float& v : hn.pixels) v = std::clamp((v + back) / (front + back), 0.0f, 1.0f);
            maps::save_png16(t, maps::to_16bit(hn));
        });
        std::printf("height: h = (d + %.4g)/%.4g, d = signed distance from the low-poly along the ray\n", double(back), double(front + back));
    }
    if (args.has("ao-out")) outputs.add(args.get("ao-out"), [&](const std::string& t) { maps::save_png(t, to_gray8(r.ambient_occlusion)); });
    if (args.has("mask-out")) outputs.add(args.get("mask-out"), [&](const std::string& t) { maps::save_png(t, r.miss_mask); });
    outputs.commit();
    for (const char* flag : {"out", "height-out", "ao-out", "mask-out"})
        if (args.has(flag)) std::printf("wrote %s\n", args.get(flag).c_str());
    return 0;
}

int run_terrain(const ParsedArgs& args) {
    if (args.positionals().size() != 2) throw UsageError("bake terrain: needs one HEIGHT image");
    if (!args.has("out")) throw UsageError("--out is required");
    const std::string out = args.get("out");
    check_outputs(args, {{"out", {".obj", ".gltf", ".glb"}}}, {args.positionals()[1]});
    bake::TerrainSettings s;
    s.width = float(args.get_double("width", 2.0, 1e-6, 1e9));
    s.height_scale = float(args.get_double("height-scale", 0.25, 0.0, 1e9));
    s.max_error = float(args.get_double("max-error", 0.0, 0.0, 1e9));
    const maps::LoadedImage img = reading_file(args.positionals()[1], [&] { return maps::load_image(args.positionals()[1]); });
    maps::ImageF height(img.image.width, img.image.height, 1);
    for (int y = 0; y < height.height; ++y)
        for (int x = 0; x < height.width; ++x) height.at(x, y) = img.image.at(x, y, 0);  // first channel
    if (height.width < 2 || height.height < 2) throw file_error(args.positionals()[1], "a terrain needs at least 2x2 pixels");
    bake::TerrainReport rep;
    const mesh::Mesh m = bake::terrain_from_height(height, s, &rep);
    if (extension_of(out) == ".obj") mesh::save_obj(out, m);
    else mesh::save_gltf(out, m);
    std::printf("wrote %s (%zu triangles, dense grid %zu, max error %.4g)\n", out.c_str(), rep.triangles, rep.dense_triangles,
                double(rep.max_error));
    return 0;
}

}  // namespace

CommandSpec bake_command() {
    CommandSpec c;
    c.name = "bake";
    c.summary = "maps from 3D models (height, high->low normals/height/AO) and terrain meshes from height maps";
    c.synopsis =
        "relief bake height MODEL --out H.png [--method depth|rays] [--resolution N] [--direction X,Y,Z] [--bits 8|16]\n"
        "       relief bake normals --low LOW --high HIGH --out N.png [--cage CAGE] [--size WxH] [--samples 1|4|16] ...\n"
        "       relief bake terrain HEIGHT.png --out T.obj|T.gltf|T.glb [--max-error E]";
    c.description =
        "height: the seed's Height Maker, orthographic from --direction (default from above, 0,-1,0), auto-fitted to the "
        "model; --method depth (the GPU depth buffer, misses black) or rays (ray casting from a mid-height plane, misses "
        "at the neutral level). normals: bakes the high-poly onto the low-poly's UV layout in the renderer's tangent "
        "basis (or --space object), rays along the low-poly normal within --front/--back (or from --cage); also "
        "--height-out, --ao-out, --mask-out (missed texels). terrain: a height map as a grid mesh, simplified to "
        "--max-error (world units) when given. Meshes: OBJ, FBX, PLY, DAE, glTF/GLB. Outputs are written atomically, "
        "and only after the whole job succeeded.";
    c.flags = {{"out", "PATH", "output file"},
               {"method", "NAME", "height: depth or rays (default depth)"},
               {"resolution", "N", "height: image side, 16..8192 (default 512)"},
               {"direction", "X,Y,Z", "height: view direction (default 0,-1,0: from above)"},
               {"bits", "N", "height: 8 or 16 bits per sample (default 8)"},
               {"ray-distance", "D", "height, rays: half the segment length around the mid plane (default: half the model's depth)"},
               {"neutral", "LEVEL", "height: level written where nothing is hit (default 127 / 32767; depth method: 0)"},
               {"low", "MESH", "normals: the low-poly (needs UVs)"},
               {"high", "MESH", "normals: the high-poly"},
               {"cage", "MESH", "normals: cage with the low-poly's topology"},
               {"size", "WxH", "normals: map size, 16..8192 (default 1024)"},
               {"samples", "N", "normals: rays per texel, 1, 4 or 16 (default 1)"},
               {"front", "D", "normals: ray reach outside the low-poly (default 5% of its diagonal)"},
               {"back", "D", "normals: ray reach inside (default = front)"},
               {"space", "NAME", "normals: tangent or object (default tangent)"},
               {"rays", "MODE", "normals: nearest (both ways, nearest hit; default) or outermost (one ray inwards from the front distance)"},
               {"dilation", "N", "normals: gutter texels to fill (default 4)"},
               {"height-out", "PATH", "normals: also bake height (16-bit PNG)"},
               {"ao-out", "PATH", "normals: also bake ambient occlusion"},
               {"ao-rays", "N", "normals: AO rays per texel (default 16)"},
               {"ao-distance", "D", "normals: AO ray length (default 10% of the high-poly's diagonal)"},
               {"mask-out", "PATH", "normals: write the miss mask (255 = missed)"},
               {"width", "W", "terrain: world size along X (default 2)"},
               {"height-scale", "S", "terrain: world height of white (default 0.25)"},
               {"max-error", "E", "terrain: simplify to this vertical error (world units)"},
               {"allow-outside-files", "", "glTF: read buffers and images whose uri is absolute or leaves the model's folder"}};
    c.min_positionals = 1;
    c.max_positionals = 2;
    c.run = [](const ParsedArgs& args) {
        const std::string mode = args.positionals()[0];
        if (mode == "height") return run_height(args);
        if (mode == "normals") return run_normals(args);
        if (mode == "terrain") return run_terrain(args);
        throw UsageError("unknown bake mode '" + mode + "' (valid: height, normals, terrain)");
    };
    return c;
}

}  // namespace relief::app
