// SPDX-License-Identifier: MIT
#include "core/error.h"
#include "maps/image.h"
#include "maps/image_compare.h"
#include "maps/image_io.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace relief;
using namespace relief::maps;

TEST(Image, EightBitConversionRoundsAndClamps) {
    ImageF f(3, 1, 1);
    f.pixels = {-0.5f, 0.5f, 2.0f};
    const Image8 b = to_8bit(f);
    EXPECT_EQ(b.pixels[0], 0);
    EXPECT_EQ(b.pixels[1], 128);  // 127.5 rounds up
    EXPECT_EQ(b.pixels[2], 255);
}

TEST(Image, SrgbTransferFunctionsInvertEachOther) {
    for (int i = 0; i <= 255; ++i) {
        const float v = float(i) / 255.0f;
        EXPECT_NEAR(linear_to_srgb(srgb_to_linear(v)), v, 1e-5f) << i;
    }
    EXPECT_NEAR(srgb_to_linear(0.5f), 0.21404f, 1e-4f);
}

TEST(ImageIo, Png8And16RoundTripExactly) {
    const std::string dir = test::output_dir("image_io");
    Image8 a(5, 3, 3);
    Image16 b(5, 3, 2);
    for (size_t i = 0; i < a.pixels.size(); ++i) a.pixels[i] = std::uint8_t(i * 17);
    for (size_t i = 0; i < b.pixels.size(); ++i) b.pixels[i] = std::uint16_t(i * 2111 + 7);
    save_png(dir + "/a.png", a);
    save_png16(dir + "/b.png", b);
    const LoadedImage la = load_image(dir + "/a.png");
    const LoadedImage lb = load_image(dir + "/b.png");
    EXPECT_EQ(la.bits_per_sample, 8);
    EXPECT_EQ(lb.bits_per_sample, 16);
    EXPECT_EQ(to_8bit(la.image).pixels, a.pixels);
    EXPECT_EQ(to_16bit(lb.image).pixels, b.pixels);
}

TEST(ImageIo, BadFilesGiveOneLineErrorsNamingTheFile) {
    const std::string dir = test::output_dir("image_io");
    const std::string empty = dir + "/empty.png", junk = dir + "/junk.png";
    std::ofstream(empty).close();
    std::ofstream(junk) << "this is not a PNG";
    for (const std::string& path : {dir + "/missing.png", empty, junk}) {
        try {
            load_image(path);
            FAIL() << "no error for " << path;
        } catch (const Error& e) {
            const std::string msg = e.what();
            EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
            EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
        }
    }
}

TEST(ImageCompare, CountsMaxMeanAndShare) {
    Image8 a(4, 1, 3, 100), b = a;
    b.at(1, 0, 2) = 110;  // one pixel off by 10
    b.at(3, 0, 0) = 97;   // one off by 3
    const CompareResult r = compare_images(a, b, {.pixel_threshold = 5});
    EXPECT_EQ(r.max_difference, 10);
    EXPECT_EQ(r.worst_x, 1);
    EXPECT_DOUBLE_EQ(r.mean_difference, 13.0 / 4.0);
    EXPECT_EQ(r.pixels_over, 1u);
    EXPECT_DOUBLE_EQ(r.share_over, 0.25);
    const Image8 heat = difference_heat_map(a, b, 10);
    EXPECT_EQ(heat.at(0, 0, 0), 0);
    EXPECT_EQ(heat.at(1, 0, 0), 255);
    EXPECT_EQ(heat.at(1, 0, 2), 255);  // full scale → white
}

TEST(ImageCompare, DifferentSizesNeverPass) {
    const CompareResult r = compare_images(Image8(4, 4, 3), Image8(4, 5, 3), {});
    EXPECT_FALSE(r.same_size);
    EXPECT_EQ(r.max_difference, 255);
}
