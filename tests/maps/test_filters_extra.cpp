// SPDX-License-Identifier: MIT
// Photo filters, extra maps (AO, cone map, packing) and the map checks.
#include "maps/extra_maps.h"
#include "maps/filters.h"
#include "maps/height_generators.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace relief::maps;

TEST(Filters, GrayscaleAverageIsTheSeedsAndRec709UsesLinearLight) {
    ImageF rgb(1, 1, 3);
    rgb.pixels = {0.9f, 0.3f, 0.0f};
    EXPECT_NEAR(grayscale(rgb, GrayscaleMethod::Average).pixels[0], 0.4f, 1e-6f);
    rgb.color_space = ColorSpace::Linear;
    EXPECT_NEAR(grayscale(rgb, GrayscaleMethod::Rec709).pixels[0], 0.2126f * 0.9f + 0.7152f * 0.3f, 1e-6f);
    rgb.color_space = ColorSpace::Srgb;
    EXPECT_NEAR(grayscale(rgb, GrayscaleMethod::Rec709).pixels[0], 0.2126f * srgb_to_linear(0.9f) + 0.7152f * srgb_to_linear(0.3f), 1e-6f);
}

TEST(Filters, BlurKeepsConstantsAndTheMeanWhenWrapping) {
    const ImageF flat(20, 10, 1, 0.3f);
    for (float v : gaussian_blur(flat, 2.5f).pixels) ASSERT_NEAR(v, 0.3f, 1e-6f);
    ImageF spike(32, 32, 1, 0.0f);
    spike.at(0, 0) = 1.0f;
    const ImageF b = gaussian_blur(spike, 2.0f, Edge::Wrap);
    double sum = 0;
    for (float v : b.pixels) sum += v;
    EXPECT_NEAR(sum, 1.0, 1e-4);  // wrapping loses nothing over the border
    EXPECT_NEAR(b.at(31, 0), b.at(1, 0), 1e-6f);  // symmetric across the wrapped edge
    EXPECT_NEAR(b.at(0, 0) / b.at(2, 0), std::exp(0.5f), 1e-4f);  // Gaussian: exp(d^2 / (2 sigma^2)) for d = 2, sigma = 2
}

TEST(Filters, MedianRemovesIsolatedOutliers) {
    ImageF img(9, 9, 1, 0.5f);
    img.at(4, 4) = 1.0f;
    img.at(1, 7) = 0.0f;
    const ImageF m = median_filter(img, 1);
    for (float v : m.pixels) ASSERT_EQ(v, 0.5f);
}

TEST(Filters, LevelsContrastInvertNormalize) {
    ImageF img(3, 1, 1);
    img.pixels = {0.2f, 0.5f, 0.8f};
    LevelsOptions lv;
    lv.in_black = 0.2f;
    lv.in_white = 0.8f;
    const ImageF l = levels(img, lv);
    EXPECT_NEAR(l.pixels[0], 0.0f, 1e-6f);
    EXPECT_NEAR(l.pixels[1], 0.5f, 1e-6f);
    EXPECT_NEAR(l.pixels[2], 1.0f, 1e-6f);
    EXPECT_NEAR(contrast(img, 2).pixels[0], 0.0f, 1e-6f);
    EXPECT_NEAR(invert(img).pixels[2], 0.2f, 1e-6f);
    const ImageF n = normalize(img);
    EXPECT_EQ(n.pixels[0], 0.0f);
    EXPECT_EQ(n.pixels[2], 1.0f);
}

TEST(Filters, HeightFromPhotoMakesBrightBumpsHigh) {
    ImageF photo(64, 64, 3, 0.4f);
    for (int y = 28; y < 36; ++y)
        for (int x = 28; x < 36; ++x)
            for (int c = 0; c < 3; ++c) photo.at(x, y, c) = 0.9f;
    const ImageF h = height_from_photo(photo, {});
    EXPECT_GT(h.at(32, 32), h.at(5, 5) + 0.3f);
    EXPECT_EQ(h.channels, 1);
}

TEST(ExtraMaps, AmbientOcclusionIsOneOnFlatAndLowerInAPit) {
    const ImageF flat(32, 32, 1, 0.5f);
    for (float v : ambient_occlusion(flat, {}).pixels) ASSERT_NEAR(v, 1.0f, 1e-6f);
    ImageF pit(32, 32, 1, 1.0f);
    pit.at(16, 16) = 0.0f;
    const ImageF ao = ambient_occlusion(pit, {});
    EXPECT_LT(ao.at(16, 16), 0.3f);  // walls one texel away, 8 texels high: almost closed
    EXPECT_NEAR(ao.at(2, 2), 1.0f, 1e-6f);
}

TEST(ExtraMaps, ConeMapConesAreNeverPierced) {
    FbmOptions o;
    o.width = o.height = 24;
    o.octaves = 3;
    const ImageF h = perlin_fbm(o);
    const ImageF cone = cone_map(h, 8);  // radius smaller than the image: the bound must stay conservative
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) {
            const float ratio = cone.at(x, y, 1);
            EXPECT_EQ(cone.at(x, y, 0), h.at(x, y));
            for (int qy = 0; qy < 24; ++qy)
                for (int qx = 0; qx < 24; ++qx) {
                    const float rise = h.at(qx, qy) - h.at(x, y);
                    if (rise <= 0) continue;
                    const float dist = std::hypot(float(qx - x), float(qy - y)) / 24.0f;
                    ASSERT_LE(ratio * rise, dist + 1e-6f) << x << "," << y << " pierced by " << qx << "," << qy;
                }
        }
    // A flat map has wide-open cones: ratio clamped to 1.
    for (float v : cone_map(ImageF(8, 8, 1, 0.5f), 4).pixels) EXPECT_TRUE(v == 0.5f || v == 1.0f);
}

TEST(ExtraMaps, PackedHeightsRoundTripAndQuantiseToTheirLevels) {
    ImageF h(5, 1, 1);
    h.pixels = {0.0f, 0.25f, 0.5f, 0.7777f, 1.0f};
    for (int bits : {8, 16, 24, 32}) {
        const Image8 packed = pack_height_bytes(h, bits);
        EXPECT_EQ(packed.channels, bits / 8);
        const ImageF back = unpack_height_bytes(packed);
        const double step = 1.0 / (std::ldexp(1.0, bits) - 1.0);
        for (size_t i = 0; i < h.pixels.size(); ++i) EXPECT_NEAR(back.pixels[i], h.pixels[i], step * 0.5 + 1e-7) << bits;
    }
    // 24 bits, high byte first: 1.0 is FF FF FF, 0.5 is 80 00 00 (round(0.5 * 16777215) = 8388608).
    const Image8 p24 = pack_height_bytes(h, 24);
    EXPECT_EQ(p24.at(4, 0, 0), 255);
    EXPECT_EQ(p24.at(2, 0, 0), 0x80);
    EXPECT_EQ(p24.at(2, 0, 1), 0x00);
    const ImageF q = quantize_height(h, 1);
    EXPECT_EQ(q.pixels[1], 0.0f);
    EXPECT_EQ(q.pixels[3], 1.0f);
}

TEST(ExtraMaps, ChecksFindSeamsLengthErrorsAndBanding) {
    FbmOptions o;
    o.width = o.height = 64;
    const ImageF tiled = perlin_fbm(o);
    const MapCheck good = check_map(tiled, false);
    EXPECT_LT(good.seam_error_x / good.interior_step_x, 1.6);
    o.tileable = false;
    o.frequency = 4.5;
    const MapCheck bad = check_map(perlin_fbm(o), false);
    EXPECT_GT(bad.seam_error_x / bad.interior_step_x, 2.5);  // tiled: < 1.6 above
    // Banding: a 3-bit quantised ramp uses 8 of the 256 codes, with gaps between them.
    ImageF ramp(256, 1, 1);
    for (int x = 0; x < 256; ++x) ramp.at(x, 0) = float(x) / 255.0f;
    const MapCheck banded = check_map(quantize_height(ramp, 3), false);
    EXPECT_EQ(banded.levels_used, 8);
    EXPECT_EQ(banded.histogram_gaps, 256 - 8);
    EXPECT_EQ(check_map(ramp, false).histogram_gaps, 0);
    // Normal length error.
    ImageF n(1, 1, 3);
    n.pixels = {0.0f, 0.0f, 0.9f};
    EXPECT_NEAR(check_map(n, true).normal_length_error_max, 0.1, 1e-6);
}
