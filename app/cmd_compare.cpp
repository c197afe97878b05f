// SPDX-License-Identifier: MIT
#include "app/commands.h"
#include "core/error.h"
#include "maps/image_compare.h"
#include "maps/image_io.h"

#include <cstdio>

namespace relief::app {

CommandSpec compare_command() {
    CommandSpec c;
    c.name = "compare";
    c.summary = "compare two images; exit 1 when they differ by more than the tolerances";
    c.synopsis = "relief compare A.png B.png [--threshold N] [--max-diff N] [--max-mean X] [--max-share P] [--diff OUT.png]";
    c.description =
        "Differences are per pixel, the largest of its channel differences in 8-bit codes. Prints the maximum,\n"
        "the mean, and the share of pixels whose difference exceeds --threshold. Exit 0 when max <= --max-diff,\n"
        "mean <= --max-mean and share <= --max-share (percent); exit 1 otherwise or when sizes differ.";
    c.flags = {{"threshold", "N", "per-pixel difference that counts a pixel as 'over' (default 0)"},
               {"max-diff", "N", "largest allowed per-pixel difference (default 0)"},
               {"max-mean", "X", "largest allowed mean difference (default: no limit)"},
               {"max-share", "P", "largest allowed percentage of pixels over the threshold (default: no limit)"},
               {"diff", "OUT.png", "write a heat map of the differences"}};
    c.min_positionals = c.max_positionals = 2;
    c.run = [](const ParsedArgs& args) {
        const std::string& pa = args.positionals()[0];
        const std::string& pb = args.positionals()[1];
        maps::CompareOptions opt;
        opt.pixel_threshold = args.get_int("threshold", 0, 0, 255);
        const int max_diff = args.get_int("max-diff", 0, 0, 255);
        const double max_mean = args.get_double("max-mean", 255.0, 0.0, 255.0);
        const double max_share = args.get_double("max-share", 100.0, 0.0, 100.0);
        check_outputs(args, {{"diff", {".png"}}}, {pa, pb});
        const maps::Image8 a = maps::to_8bit(reading_file(pa, [&] { return maps::load_image(pa); }).image);
        const maps::Image8 b = maps::to_8bit(reading_file(pb, [&] { return maps::load_image(pb); }).image);
        const maps::CompareResult r = maps::compare_images(a, b, opt);
        if (!r.same_size) {
            std::printf("FAIL: %s is %dx%d, %s is %dx%d\n", pa.c_str(), a.width, a.height, pb.c_str(), b.width, b.height);
            return 1;
        }
        if (args.has("diff")) maps::save_png(args.get("diff"), maps::difference_heat_map(a, b));
        const bool pass = r.max_difference <= max_diff && r.mean_difference <= max_mean && 100.0 * r.share_over <= max_share;
        std::printf("%s: %s\n", pass ? "PASS" : "FAIL", maps::describe(r, opt).c_str());
        return pass ? 0 : 1;
    };
    return c;
}

}  // namespace relief::app
