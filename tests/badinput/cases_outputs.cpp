// SPDX-License-Identifier: MIT
// Output paths: empty, a directory, a missing or unwritable folder, the wrong extension, an output that is
// another output or an input (also through a symlink), bench's out-dir.
#include "tests/badinput/bad_input.h"

#include <filesystem>

namespace {

using namespace relief::test;

void two_pngs(const std::string& dir) {
    write_file(dir, "a.png", tiny_png());
    write_file(dir, "b.png", tiny_png());
}
void quad(const std::string& dir) { write_file(dir, "m.obj", tiny_obj()); }
void unwritable_dir(const std::string& dir) {
    make_dir(dir, "ro");
    std::filesystem::permissions(dir + "/ro", std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
}

CaseList output_cases() {
    return {
        {"render_out_empty", "render --out ''", 2, "--out: the path is empty", {}, "", OutputCheck::None},
        {"render_out_inline_empty", "render --out=", 2, "--out: the path is empty", {}, "", OutputCheck::None},
        {"render_out_directory", "render --out {dir}", 1, "is a directory", {}, "", OutputCheck::None},
        {"render_out_missing_folder", "render --out {dir}/missing/out.png", 1, "does not exist", {}, "missing/out.png"},
        {"render_out_jpg", "render --out {out}", 2, "must end in .png", {}, "out.jpg"},
        {"render_techniques_out_jpg", "render --techniques phong --out {out}", 2, "must end in .png", {}, "out.jpg"},
        {"render_out_no_extension", "render --out {out}", 2, "must end in .png", {}, "out"},
        {"render_out_unwritable", "render --out {out}", 1, "is not writable", unwritable_dir, "ro/out.png",
         OutputCheck::Normal, true},
        {"render_out_twice", "render --out {out} --out {dir}/b.png", 2, "--out given more than once"},
        {"view_screenshot_jpg", "view --frames 1 --screenshot {out}", 2, "--screenshot", {}, "shot.jpg"},
        {"view_screenshot_is_input", "view {dir}/a.png --frames 1 --screenshot {out}", 2, "is also an input", two_pngs,
         "a.png", OutputCheck::IntactOnly},
        {"compare_diff_jpg", "compare {dir}/a.png {dir}/b.png --diff {out}", 2, "--diff", two_pngs, "d.jpg"},
        {"compare_diff_is_input", "compare {dir}/a.png {dir}/b.png --diff {out}", 2, "is also an input", two_pngs,
         "b.png", OutputCheck::IntactOnly},
        {"compare_diff_missing_folder", "compare {dir}/a.png {dir}/b.png --diff {out}", 1, "does not exist", two_pngs,
         "no/d.png"},
        {"gen_out_tga", "gen perlin:size=16 --out {out}", 2, "unsupported output format '.tga'", {}, "out.tga"},
        {"gen_out_empty", "gen perlin:size=16 --out ''", 2, "--out: the path is empty", {}, "", OutputCheck::None},
        {"gen_out_is_input", "gen --in {dir}/a.png grayscale --out {out}", 2, "is also an input", two_pngs, "a.png",
         OutputCheck::IntactOnly},
        {"gen_out_symlink_to_input", "gen --in {dir}/a.png grayscale --out {dir}/link.png", 2, "is also an input",
         [](const std::string& d) { two_pngs(d), make_symlink(d, "link.png", "a.png"); }, "a.png",
         OutputCheck::IntactOnly},
        {"gen_out_directory", "gen perlin:size=16 --out {dir}/sub.png", 1, "is a directory",
         [](const std::string& d) { make_dir(d, "sub.png"); }, "", OutputCheck::None},
        {"gen_out_missing_folder", "gen perlin:size=16 --out {out}", 1, "does not exist", {}, "x/y/out.png"},
        {"bake_normals_out_twice", "bake normals --low {dir}/m.obj --high {dir}/m.obj --out {out} --mask-out {out}", 2,
         "--mask-out: ", quad},
        {"bake_normals_height_is_ao",
         "bake normals --low {dir}/m.obj --high {dir}/m.obj --height-out {out} --ao-out {dir}/./out.png", 2,
         "is also the output of --height-out", quad},
        {"bake_normals_out_is_low", "bake normals --low {dir}/m.obj --high {dir}/m.obj --out {dir}/m.obj", 2,
         "is also an input", quad, "m.obj", OutputCheck::IntactOnly},
        {"bake_height_out_jpg", "bake height {dir}/m.obj --out {out}", 2, "must end in .png, .tif, .tiff, .exr", quad,
         "h.jpg"},
        {"bake_height_out_png_float", "bake height {dir}/m.obj --bits 32 --out {out}", 2, "--bits: ", quad, "h.png"},
        {"bake_height_out_is_model", "bake height {dir}/m.obj --out {dir}/m.obj", 2, "is also an input", quad, "m.obj",
         OutputCheck::IntactOnly},
        {"bake_terrain_out_stl", "bake terrain {dir}/a.png --out {out}", 2, "must end in .obj, .gltf, .glb", two_pngs,
         "t.stl"},
        {"bake_terrain_out_is_input", "bake terrain {dir}/a.png --out {dir}/a.png", 2, "is also an input", two_pngs,
         "a.png", OutputCheck::IntactOnly},
        {"bench_frames_zero_leaves_no_folder", "bench --frames 0 --out-dir {out}", 2, "--frames", {}, "bench-out"},
        {"bench_out_dir_is_file", "bench --frames 1 --out-dir {dir}/a.png", 1, "is not a directory", two_pngs, "a.png",
         OutputCheck::IntactOnly},
        {"bench_out_dir_missing_parent", "bench --frames 1 --out-dir {out}", 1, "does not exist", {}, "no/such/dir"},
    };
}

}  // namespace

RELIEF_BAD_INPUT_CASES(Outputs, output_cases());
