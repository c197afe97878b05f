// SPDX-License-Identifier: MIT
// `relief bake height|normals|terrain`: maps from 3D models and models from maps (bake/, renderer/depth_height_map).
// Each mode's settings are the bake library's parameter declarations (bake::height_bake_params,
// map_bake_params, terrain_params): their flags, --help lines and checks are generated from them; files and the
// view direction are this command's own flags. A mode accepts only its own flags.
#include "app/commands.h"
#include "bake/height_from_model.h"
#include "bake/map_baker.h"
#include "bake/terrain.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/params.h"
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

/// One bake mode: its settings (declared in bake/, generated as flags) and its own file/vector flags.
struct BakeMode {
    std::string name;
    std::vector<ParamSpec> settings;
    std::vector<FlagSpec> own_flags;
    int positionals;  ///< including the mode word
    std::string positional_hint;
    int (*run)(const ParsedArgs&, const ParamValues&);
};

int run_height(const ParsedArgs& args, const ParamValues& v) {
    const std::string model = args.positionals()[1], out = args.get("out");
    const std::string method = v.get_choice("method");
    const int bits = std::stoi(v.get_choice("bits"));
    const int resolution = v.get_int("resolution");
    const glm::vec3 direction = parse_direction(args.get("direction", "0,-1,0"));
    const float ray_distance = v.get_float("ray-distance");
    const int neutral = v.get_int("neutral");
    if (neutral > (1 << bits) - 1)
        throw UsageError("--neutral: must be -1.." + std::to_string((1 << bits) - 1) + " with --bits " + std::to_string(bits) +
                         ", not '" + std::to_string(neutral) + "'");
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
    const std::uint32_t miss_level = neutral >= 0 ? std::uint32_t(neutral) : method == "depth" ? 0u : bake::neutral_level(bits);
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

int run_normals(const ParsedArgs& args, const ParamValues& v) {
    if (!args.has("low") || !args.has("high")) throw UsageError("--low and --high are required");
    if (!args.has("out") && !args.has("height-out") && !args.has("ao-out"))
        throw UsageError("--out (normal map), --height-out or --ao-out is required");
    bake::MapBakeSettings s;
    bake::apply_map_bake_values(v, s);
    if (const std::string size = args.get("size"); size.find('x') != std::string::npos)
        s.height = std::stoi(size.substr(size.find('x') + 1));  // --size WxH (both sides checked by run_mode)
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
            for (float& x : hn.pixels) x = std::clamp((x + back) / (front + back), 0.0f, 1.0f);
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

int run_terrain(const ParsedArgs& args, const ParamValues& v) {
    const std::string out = args.get("out");
    check_outputs(args, {{"out", {".obj", ".gltf", ".glb"}}}, {args.positionals()[1]});
    bake::TerrainSettings s;
    bake::apply_terrain_values(v, s);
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

std::vector<BakeMode> bake_modes() {
    const FlagSpec out{"out", "PATH", "output file (required)"};
    const FlagSpec allow_outside{"allow-outside-files", "", "glTF: read buffers and images whose uri is absolute or leaves the model's folder"};
    return {
        {"height", bake::height_bake_params(), {out, {"direction", "X,Y,Z", "view direction (default 0,-1,0: from above)"}, allow_outside}, 2,
         "one MODEL file", run_height},
        {"normals", bake::map_bake_params(),
         {{"low", "MESH", "the low-poly (needs UVs)"},
          {"high", "MESH", "the high-poly"},
          {"cage", "MESH", "cage with the low-poly's topology"},
          {"out", "PATH", "the normal map"},
          {"height-out", "PATH", "also bake height (16-bit PNG)"},
          {"ao-out", "PATH", "also bake ambient occlusion"},
          {"mask-out", "PATH", "write the miss mask (255 = missed)"},
          allow_outside},
         1, "no positional arguments (use --low/--high)", run_normals},
        {"terrain", bake::terrain_params(), {out}, 2, "one HEIGHT image", run_terrain},
    };
}

std::vector<std::string> flag_names(const BakeMode& m) {
    std::vector<std::string> names;
    for (const FlagSpec& f : m.own_flags) names.push_back(f.name);
    for (const ParamSpec& p : m.settings) names.push_back(p.key);
    return names;
}

/// A setting as a flag: value name and help from its declaration.
FlagSpec setting_flag(const ParamSpec& p) {
    std::string value_name = p.type == ParamType::Choice ? "" : p.type == ParamType::Int ? "N" : "X";
    if (p.type == ParamType::Choice)
        for (const std::string& c : p.choices) value_name += (value_name.empty() ? "" : "|") + c;
    std::string help = p.help + " (";
    if (p.type == ParamType::Int || (p.type == ParamType::Float && p.max < 1e9)) help += describe_range(p).substr(p.type == ParamType::Int ? 4 : 6) + ", ";
    help += "default " + format_value(p, p.default_value) + ")";
    return {p.key, value_name, help};
}

/// Every mode's flags, each once, its help prefixed with the modes that take it ("normals: ...").
std::vector<FlagSpec> all_flags(const std::vector<BakeMode>& modes) {
    std::vector<FlagSpec> flags;
    std::vector<std::string> owners;
    const auto add = [&](const FlagSpec& f, const std::string& mode) {
        for (size_t i = 0; i < flags.size(); ++i)
            if (flags[i].name == f.name) return void(owners[i] += ", " + mode);
        flags.push_back(f);
        owners.push_back(mode);
    };
    for (const BakeMode& m : modes) {
        for (const FlagSpec& f : m.own_flags) add(f, m.name);
        for (const ParamSpec& p : m.settings) add(setting_flag(p), m.name);
    }
    for (size_t i = 0; i < flags.size(); ++i) flags[i].help = owners[i] + ": " + flags[i].help;
    return flags;
}

int run_mode(const BakeMode& mode, const std::vector<BakeMode>& modes, const ParsedArgs& args) {
    const std::vector<std::string> mine = flag_names(mode);
    for (const BakeMode& other : modes)
        for (const std::string& flag : flag_names(other))
            if (args.has(flag) && std::find(mine.begin(), mine.end(), flag) == mine.end()) {
                std::string list;
                for (const std::string& f : mine) list += (list.empty() ? "--" : ", --") + f;
                throw UsageError("--" + flag + ": not a flag of 'bake " + mode.name + "' (its flags: " + list + ")");
            }
    if (int(args.positionals().size()) != mode.positionals) throw UsageError("bake " + mode.name + ": needs " + mode.positional_hint);
    if (mode.name != "normals" && !args.has("out")) throw UsageError("--out is required");
    ParamValues values(mode.name, mode.settings, "");
    for (const ParamSpec& p : mode.settings) {
        if (!args.has(p.key)) continue;
        try {
            const std::string text = args.get(p.key);
            const size_t x = p.key == "size" ? text.find('x') : std::string::npos;
            if (x == std::string::npos) {
                values.set_text(p.key, text);
            } else {  // "WxH": each side checked as the size; the height is read back in run_normals
                values.set_text(p.key, text.substr(x + 1));
                values.set_text(p.key, text.substr(0, x));
            }
        } catch (const Error& e) {
            throw UsageError(std::string("--") + e.what());  // the library names the setting; the flag is it with "--"
        }
    }
    return mode.run(args, values);
}

}  // namespace

CommandSpec bake_command() {
    CommandSpec c;
    c.name = "bake";
    c.summary = "maps from 3D models (height, high->low normals/height/AO) and terrain meshes from height maps";
    c.synopsis =
        "relief bake height MODEL --out H.png [--method depth|rays] [--resolution N] [--direction X,Y,Z] [--bits 8|16]\n"
        "       relief bake normals --low LOW --high HIGH --out N.png [--cage CAGE] [--size N|WxH] [--samples 1|4|16] ...\n"
        "       relief bake terrain HEIGHT.png --out T.obj|T.gltf|T.glb [--max-error E]";
    c.description =
        "height: the seed's Height Maker, orthographic from --direction (default from above, 0,-1,0), auto-fitted to the "
        "model; --method depth (the GPU depth buffer, misses black) or rays (ray casting from a mid-height plane, misses "
        "at the neutral level). normals: bakes the high-poly onto the low-poly's UV layout in the renderer's tangent "
        "basis (or --space object), rays along the low-poly normal within --front/--back (or from --cage); also "
        "--height-out, --ao-out, --mask-out (missed texels). terrain: a height map as a grid mesh, simplified to "
        "--max-error (world units) when given. Each mode takes only its own flags (listed below with their modes). "
        "Meshes: OBJ, FBX, PLY, DAE, glTF/GLB. Outputs are written atomically, and only after the whole job succeeded.";
    const std::vector<BakeMode> modes = bake_modes();
    c.flags = all_flags(modes);
    c.min_positionals = 1;
    c.max_positionals = 2;
    c.run = [](const ParsedArgs& args) {
        const std::vector<BakeMode> modes = bake_modes();
        const std::string mode = args.positionals()[0];
        for (const BakeMode& m : modes)
            if (m.name == mode) return run_mode(m, modes, args);
        throw UsageError("unknown bake mode '" + mode + "' (valid: height, normals, terrain)");
    };
    return c;
}

}  // namespace relief::app
