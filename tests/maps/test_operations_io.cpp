// SPDX-License-Identifier: MIT
// The operation registry, file formats, and bad input (files in tests/data/maps/).
#include "core/error.h"
#include "maps/extra_maps.h"
#include "maps/filters.h"
#include "maps/image_io.h"
#include "maps/image_limits.h"
#include "maps/operations.h"
#include "tests/support/test_paths.h"

#include "tests/support/error_text.h"

#include <gtest/gtest.h>
#include <tiffio.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace relief;
using namespace relief::maps;

namespace {
using test::error_of;
std::string bad(const std::string& name) { return test::data_dir() + "/maps/" + name; }
}  // namespace

TEST(Operations, EveryOperationRunsWithItsDefaultsOnASmallInput) {
    const std::vector<OperationSpec> ops = all_operations();
    ASSERT_GE(ops.size(), 20u);
    Map photo;
    photo.image = ImageF(24, 24, 3, 0.5f);
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) photo.image.at(x, y, 1) = float((x * 7 + y * 3) % 24) / 24.0f;
    for (const OperationSpec& op : ops) {
        std::map<std::string, std::string> params;
        if (op.inputs == 0) {
            params["size"] = "32";  // keep generators small
        }
        std::vector<Map> inputs(size_t(op.inputs), photo);
        std::vector<std::string> report;
        const Map out = run_operation(op.name, inputs, params, {}, &report);
        EXPECT_FALSE(out.image.empty()) << op.name;
        for (float v : out.image.pixels) ASSERT_TRUE(std::isfinite(v)) << op.name;
        if (op.name == "check") {
            EXPECT_EQ(report.size(), 3u);
        }
    }
}

TEST(Operations, ListShowsEveryOperationAndParameterWithRanges) {
    const std::vector<OperationSpec> ops = all_operations();
    const std::string list = describe_operations(ops);
    for (const OperationSpec& op : ops) {
        EXPECT_NE(list.find(op.name + "  ("), std::string::npos) << op.name;
        for (const ParamSpec& p : op.params)
            EXPECT_NE(list.find(p.key + "=" + format_value(p, p.default_value)), std::string::npos) << op.name << "." << p.key;
    }
    EXPECT_NE(list.find("    method=sobel           [sobel|gradient|scharr|prewitt]"), std::string::npos);
    EXPECT_NE(list.find("    octaves=4              [int 1..16]"), std::string::npos);
}

TEST(Operations, ParametersAreCheckedWithOneLineErrors) {
    const std::vector<OperationSpec> ops = all_operations();
    const OperationSpec& normal = *find_operation(ops, "normal");
    EXPECT_EQ(error_of([&] { resolve_params(normal, {{"strength", "5000"}}); }), "normal: strength: must be a number in 0..1000, not '5000'");
    EXPECT_EQ(error_of([&] { resolve_params(normal, {{"method", "magic"}}); }),
              "normal: method: must be sobel, gradient, scharr or prewitt, not 'magic'");
    EXPECT_EQ(error_of([&] { resolve_params(normal, {{"strenght", "2"}}); }),
              "normal: unknown parameter 'strenght' (valid: method (choice sobel|gradient|scharr|prewitt), strength (float 0..1000), "
              "depth (float 0..1000), edge (choice auto|clamp|wrap), green (choice opengl|directx), alpha (bool))");
    EXPECT_EQ(error_of([&] { resolve_params(*find_operation(ops, "median"), {{"r", "1.5"}}); }),
              "median: r: must be a whole number in 0..16, not '1.5'");
    EXPECT_EQ(error_of([&] { resolve_params(normal, {{"strength", "nan"}}); }), "normal: strength: must be a number in 0..1000, not 'nan'");
    // The kernels check the same declared ranges when called directly.
    EXPECT_EQ(error_of([] { median_filter(ImageF(4, 4, 1), 17); }), "median: r: must be a whole number in 0..16, not '17'");
    EXPECT_EQ(error_of([] { cone_map(ImageF(4, 4, 1), 0); }), "cone: radius: must be a whole number in 1..512, not '0'");
    EXPECT_EQ(error_of([&] { run_operation("sharpen", {}, {}); }), "unknown operation 'sharpen' (relief gen --list shows them)");
    EXPECT_EQ(error_of([&] { run_operation("blur", {}, {}); }), "blur: needs 1 input image(s), has 0");
    EXPECT_EQ(error_of([&] { parse_step("normal:strength"); }), "normal: 'strength' is not key=value (in 'normal:strength')");
    EXPECT_EQ(error_of([&] { parse_step("normal:a=1,a=2"); }), "normal: parameter 'a' given twice");
    const PipelineStep s = parse_step("normal:method=sobel,strength=2");
    EXPECT_EQ(s.operation, "normal");
    EXPECT_EQ(s.params.at("strength"), "2");
}

TEST(Operations, ProgressReachesOneAndReturningFalseCancels) {
    float last = -1;
    int calls = 0;
    run_operation("perlin", {}, {{"size", "128"}}, [&](float f) {
        EXPECT_GE(f, last);  // monotonic
        last = f;
        ++calls;
        return true;
    });
    EXPECT_EQ(last, 1.0f);
    EXPECT_GT(calls, 1);
    EXPECT_THROW(run_operation("perlin", {}, {{"size", "256"}}, [](float) { return false; }), Cancelled);
    Map h;
    h.image = ImageF(64, 64, 1, 0.5f);
    h.kind = MapKind::Height;
    int seen = 0;
    EXPECT_THROW(run_operation("blur", {h}, {{"r", "3"}}, [&](float) { return ++seen < 3; }), Cancelled);
}

TEST(FileFormats, TiffExrHgtAnd16BitPngLoad) {
    const std::string dir = test::output_dir("maps_io");
    // EXR round trip (float, RGB).
    ImageF f(7, 5, 3);
    for (size_t i = 0; i < f.pixels.size(); ++i) f.pixels[i] = float(i) * 0.37f - 3.0f;
    save_exr(dir + "/f.exr", f);
    const LoadedImage e = load_image(dir + "/f.exr");
    EXPECT_EQ(e.bits_per_sample, 32);
    EXPECT_EQ(e.image.channels, 3);
    EXPECT_EQ(e.image.pixels, f.pixels);
    // 16-bit TIFF written with libtiff.
    TIFF* t = TIFFOpen((dir + "/g16.tif").c_str(), "w");
    ASSERT_NE(t, nullptr);
    TIFFSetField(t, TIFFTAG_IMAGEWIDTH, 4);
    TIFFSetField(t, TIFFTAG_IMAGELENGTH, 2);
    TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, 1);
    TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, 16);
    TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
    TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    for (std::uint32_t y = 0; y < 2; ++y) {
        std::uint16_t row[4] = {0, 1000, 40000, 65535};
        TIFFWriteScanline(t, row, y, 0);
    }
    TIFFClose(t);
    const LoadedImage g = load_image(dir + "/g16.tif");
    EXPECT_EQ(g.bits_per_sample, 16);
    EXPECT_FLOAT_EQ(g.image.at(1, 1), 1000.0f / 65535.0f);
    EXPECT_FLOAT_EQ(g.image.at(3, 0), 1.0f);
    // SRTM: 3x3 big-endian int16 with one void (-32768).
    const std::int16_t metres[9] = {100, 150, 200, 250, 300, -32768, 120, 130, 140};
    std::ofstream hgt(dir + "/N00E000.hgt", std::ios::binary);
    for (std::int16_t m : metres) {
        const auto u = std::uint16_t(m);
        const char b[2] = {char(u >> 8), char(u & 0xff)};
        hgt.write(b, 2);
    }
    hgt.close();
    const LoadedImage s = load_image(dir + "/N00E000.hgt");
    EXPECT_EQ(s.image.width, 3);
    EXPECT_EQ(s.elevation_min, 100);
    EXPECT_EQ(s.elevation_max, 300);
    EXPECT_FLOAT_EQ(s.image.at(1, 0), 0.25f);
    EXPECT_FLOAT_EQ(s.image.at(2, 1), 0.0f);  // the void takes the lowest level
    // A 16-bit normal map saved through save_map decodes back exactly to flat.
    Map n;
    n.kind = MapKind::Normal;
    n.image = ImageF(4, 4, 3, 0.0f);
    for (size_t i = 2; i < n.image.pixels.size(); i += 3) n.image.pixels[i] = 1.0f;
    save_map(dir + "/n16.png", n, 16);
    const Map back = load_map(dir + "/n16.png");
    EXPECT_EQ(back.bits_per_sample, 16);
    const ImageF decoded = decode_normals(back.image, 16);
    EXPECT_EQ(decoded.pixels[0], 0.0f);
    EXPECT_EQ(decoded.pixels[2], 1.0f);
    // Colour spaces: an 8-bit RGB PNG loads as an sRGB photo, and EXR (linear light) gets it decoded.
    Image8 photo(2, 1, 3, 128);
    save_png(dir + "/photo.png", photo);
    Map p = load_map(dir + "/photo.png");
    EXPECT_EQ(p.image.color_space, ColorSpace::Srgb);
    save_map(dir + "/photo.exr", p);
    EXPECT_NEAR(load_image(dir + "/photo.exr").image.pixels[0], srgb_to_linear(128.0f / 255.0f), 1e-6f);
    save_map(dir + "/photo_again.png", p);  // PNG keeps the stored codes
    EXPECT_EQ(to_8bit(load_image(dir + "/photo_again.png").image).pixels[0], 128);
}

TEST(BadInput, EveryBadFileGivesAOneLineErrorNamingIt) {
    const std::pair<const char*, const char*> cases[] = {
        {"empty.png", "file is empty"},
        {"not-an-image.png", "not a readable image"},
        {"truncated.png", "cannot decode PNG"},
        {"huge.png", "image is 20000x20000, over the limit of 16384 per side"},
        {"zero-size.png", "image has zero size"},
        {"truncated.tif", "not a readable TIFF"},
        {"garbage.tif", "TIFF"},
        {"huge-strip.tif", "TIFF"},
        {"inf.tif", "Inf sample at texel (2, 6)"},
        {"nan.exr", "NaN sample at texel (3, 5)"},
        {"truncated.exr", "cannot read OpenEXR"},
        {"odd-size.hgt", "not an SRTM tile"},
        {"truncated.hdr", "Radiance pixel data is truncated"},
        {"missing.png", "file not found"},
    };
    for (const auto& [file, problem] : cases) {
        const std::string path = bad(file);
        const std::string e = error_of([&] { load_map(path); });
        EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
        EXPECT_NE(e.find(problem), std::string::npos) << file << " -> " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
}

// fuzz_tiff's finding: a 274-byte TIFF within the pixel limits whose strip made libtiff's RGBA reader ask for
// 8.4 GB. No allocation inside libtiff may exceed what the largest accepted image needs uncompressed; under
// the fuzz targets' 512 x 512 cap that is 4 MB, so the file is refused with one line instead.
TEST(BadInput, ATiffStripLargerThanAnyAcceptedImageIsRefusedNotAllocated) {
    const std::uint64_t before = max_image_pixels();
    set_max_image_pixels(512 * 512);
    const std::string path = bad("huge-strip.tif");
    const std::string e = error_of([&] { load_map(path); });
    set_max_image_pixels(before);
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
    EXPECT_NE(e.find("TIFF"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(BadInput, OversizedAndEmptyGeneratorsAndSavesAreRefused) {
    EXPECT_EQ(error_of([] { run_operation("perlin", {}, {{"size", "16385"}}); }), "perlin: size: must be a whole number in 1..16384, not '16385'");
    EXPECT_EQ(error_of([] { run_operation("perlin", {}, {{"size", "0"}}); }), "perlin: size: must be a whole number in 1..16384, not '0'");
    Map empty;
    EXPECT_EQ(error_of([&] { run_operation("blur", {empty}, {}); }), "blur: an input image is empty");
    const std::string out = test::output_dir("maps_io") + "/never.png";
    std::filesystem::remove(out);
    EXPECT_NE(error_of([&] { save_map(out, empty); }).find("nothing to save"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(out));
}
