// SPDX-License-Identifier: MIT
// `relief gen`: runs a pipeline of map operations (maps/operations.h) in one command.
#include "app/commands.h"
#include "core/error.h"
#include "maps/operations.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

namespace relief::app {

namespace {

// A one-line progress bar on stderr, redrawn at most every 100 ms.
class ProgressBar {
public:
    explicit ProgressBar(bool enabled) : enabled_(enabled) {}
    maps::ProgressFn callback(const std::string& label, int step, int steps) {
        if (!enabled_) return {};
        return [this, label, step, steps](float f) {
            const auto now = std::chrono::steady_clock::now();
            if (f < 1.0f && now - last_ < std::chrono::milliseconds(100)) return true;
            last_ = now;
            const int width = 30, filled = int(f * float(width) + 0.5f);
            std::fprintf(stderr, "\r[%d/%d] %-18s [%s%s] %3d%%", step, steps, label.c_str(), std::string(size_t(filled), '#').c_str(),
                         std::string(size_t(width - filled), ' ').c_str(), int(f * 100.0f + 0.5f));
            std::fflush(stderr);
            drawn_ = true;
            return true;
        };
    }
    void finish() {
        if (drawn_) std::fprintf(stderr, "\n");
        drawn_ = false;
    }

private:
    bool enabled_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point last_{};
};

}  // namespace

CommandSpec gen_command() {
    CommandSpec c;
    c.name = "gen";
    c.summary = "make height, normal and other maps with a pipeline of operations (--list shows them)";
    c.synopsis = "relief gen [--in FILE]... STEP... --out FILE [--bits 8|16|32]   (STEP = name or name:key=value,...)";
    c.description =
        "Runs the steps left to right on the --in images (a generator such as perlin starts without one).\n"
        "Examples:\n"
        "  relief gen --in bricks.jpg grayscale median:r=1 blur:r=2 normal:method=sobel,strength=2 --out n.png\n"
        "  relief gen perlin:size=512,octaves=4 normal --out n.png\n"
        "  relief gen --in l.png --in r.png --in t.png --in b.png photometric:elevation=45 --out n.png\n"
        "Normal maps are written with the 8-bit encoding whose flat normal is exactly (128,128,255)\n"
        "(n = (code - 128)/127; 16-bit: n = (code - 32768)/32767); float files (EXR, 32-bit TIFF) store\n"
        "c = (n + 1)/2 as Blender and Substance read it. Every normal map carries its green convention and\n"
        "encoding as text (PNG tEXt, EXR attribute, TIFF ImageDescription), which relief reads back.";
    c.flags = {{"in", "FILE", "an input image (PNG/JPEG/TGA/BMP/TIFF/EXR/.hgt)", true},
               {"out", "FILE", "the result (.png, .tif or .exr); written atomically"},
               {"bits", "8|16|32", "bits per sample: PNG 8|16, TIFF 8|16|32 (float), EXR 16 (half)|32 (float); default: EXR 32, "
                                   "heights computed in float 16, else 8"},
               {"list", "", "list every operation with its parameters, ranges and defaults"},
               {"progress", "", "draw the progress bar even when stderr is not a terminal"},
               {"quiet", "", "no progress bar and no report"},
               {"verbose", "", "print the load, compute (per step) and save times"}};
    c.min_positionals = 0;
    c.max_positionals = 1000;
    c.run = [](const ParsedArgs& args) {
        const std::vector<maps::OperationSpec> ops = maps::all_operations();
        if (args.has("list")) {
            std::cout << maps::describe_operations(ops);
            return 0;
        }
        if (args.positionals().empty()) throw UsageError("no steps given (relief gen --list shows the operations)");
        if (!args.has("out")) throw UsageError("--out is required");
        const int bits = args.get_int("bits", 0, 8, 32);
        if (bits != 0 && bits != 8 && bits != 16 && bits != 32) throw UsageError("--bits: " + std::to_string(bits) + " is not 8, 16 or 32");
        if (args.get("out").empty()) throw UsageError("--out: the path is empty");
        try {
            maps::check_save_format(args.get("out"), bits);
        } catch (const Error& e) {
            throw UsageError(e.what());
        }
        // Parse and check every step before any work, so a typo in the last one costs nothing.
        std::vector<maps::PipelineStep> steps;
        // Every problem found here is in the command line: a usage error (exit 2).
        for (const std::string& text : args.positionals()) {
            maps::PipelineStep s = as_usage([&] { return maps::parse_step(text); });
            const maps::OperationSpec* spec = maps::find_operation(ops, s.operation);
            if (!spec) throw UsageError("unknown operation '" + s.operation + "' (relief gen --list shows them)");
            as_usage([&] { maps::resolve_params(*spec, s.params); });
            steps.push_back(std::move(s));
        }
        // Each step's number of inputs is known from the command line too: --in images, then one per step.
        size_t images = args.get_all("in").size();
        for (const maps::PipelineStep& s : steps) {
            const maps::OperationSpec& spec = *maps::find_operation(ops, s.operation);
            if (spec.inputs == 0 && images != 0)
                throw UsageError(spec.name + ": creates an image, so it must come first (no --in and no earlier step)");
            if (spec.inputs != 0 && size_t(spec.inputs) != images)
                throw UsageError(spec.name + ": needs " + std::to_string(spec.inputs) + " input image(s), has " + std::to_string(images));
            images = 1;
        }
        // And the output, before the work (an 8192² pipeline takes minutes): directory, not an input (the format
        // was checked above).
        check_outputs(args, {{"out", {}}}, args.get_all("in"));
        using Clock = std::chrono::steady_clock;
        const bool verbose = args.has("verbose");
        auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
        std::vector<maps::Map> current;
        for (const std::string& path : args.get_all("in")) {
            const auto t = Clock::now();
            current.push_back(reading_file(path, [&] { return maps::load_map(path); }));
            if (verbose) std::printf("load %s: %.3f s\n", path.c_str(), seconds_since(t));
        }
        const bool quiet = args.has("quiet");
        ProgressBar bar(!quiet && (args.has("progress") || isatty(STDERR_FILENO)));
        for (size_t i = 0; i < steps.size(); ++i) {
            std::vector<std::string> report;
            const auto t = Clock::now();
            maps::Map out = maps::run_operation(steps[i].operation, current, steps[i].params,
                                                bar.callback(steps[i].operation, int(i + 1), int(steps.size())), &report);
            bar.finish();
            if (verbose) std::printf("compute %s: %.3f s\n", steps[i].operation.c_str(), seconds_since(t));
            if (!quiet)
                for (const std::string& line : report) std::printf("%s: %s\n", steps[i].operation.c_str(), line.c_str());
            current = {std::move(out)};
        }
        if (current.size() != 1) throw Error("the pipeline ends with " + std::to_string(current.size()) + " images; add a step that combines them");
        const auto t = Clock::now();
        const int written_bits = bits ? bits : maps::default_save_bits(args.get("out"), current[0]);
        maps::save_map(args.get("out"), current[0], written_bits);
        if (verbose) std::printf("save %s: %.3f s\n", args.get("out").c_str(), seconds_since(t));
        if (!quiet)
            std::printf("wrote %s (%dx%d, %d bits)\n", args.get("out").c_str(), current[0].image.width, current[0].image.height, written_bits);
        return 0;
    };
    return c;
}

}  // namespace relief::app
