// SPDX-License-Identifier: MIT
// Height generators: Perlin against Ken Perlin's reference, tiling, determinism.
#include "core/error.h"
#include "core/intended_wrap.h"
#include "maps/height_generators.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

using namespace relief::maps;

namespace {

// Ken Perlin's reference implementation of improved noise ("Improving Noise", SIGGRAPH 2002; the Java
// code at mrl.nyu.edu/~perlin/noise/), transcribed independently of maps/ so the library is checked
// against the published algorithm, not against itself.
namespace reference {
const int permutation[256] = {
    151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225, 140, 36, 103, 30, 69, 142, 8, 99, 37, 240, 21, 10,
    23, 190, 6, 148, 247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219, 203, 117, 35, 11, 32, 57, 177, 33, 88, 237, 149, 56, 87,
    174, 20, 125, 136, 171, 168, 68, 175, 74, 165, 71, 134, 139, 48, 27, 166, 77, 146, 158, 231, 83, 111, 229, 122, 60, 211, 133,
    230, 220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54, 65, 25, 63, 161, 1, 216, 80, 73, 209, 76, 132, 187, 208, 89, 18,
    169, 200, 196, 135, 130, 116, 188, 159, 86, 164, 100, 109, 198, 173, 186, 3, 64, 52, 217, 226, 250, 124, 123, 5, 202, 38, 147,
    118, 126, 255, 82, 85, 212, 207, 206, 59, 227, 47, 16, 58, 17, 182, 189, 28, 42, 223, 183, 170, 213, 119, 248, 152, 2, 44,
    154, 163, 70, 221, 153, 101, 155, 167, 43, 172, 9, 129, 22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232, 178, 185, 112, 104,
    218, 246, 97, 228, 251, 34, 242, 193, 238, 210, 144, 12, 191, 179, 162, 241, 81, 51, 145, 235, 249, 14, 239, 107, 49, 192,
    214, 31, 181, 199, 106, 157, 184, 84, 204, 176, 115, 121, 50, 45, 127, 4, 150, 254, 138, 236, 205, 93, 222, 114, 67, 29, 24,
    72, 243, 141, 128, 195, 78, 66, 215, 61, 156, 180};
int p(int i) { return permutation[i & 255]; }  // p[i] of the doubled 512-entry table
double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
double lerp(double t, double a, double b) { return a + t * (b - a); }
double grad(int hash, double x, double y, double z) {
    int h = hash & 15;
    double u = h < 8 ? x : y, v = h < 4 ? y : h == 12 || h == 14 ? x : z;
    return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}
double noise(double x, double y, double z) {
    int X = (int)std::floor(x) & 255, Y = (int)std::floor(y) & 255, Z = (int)std::floor(z) & 255;
    x -= std::floor(x);
    y -= std::floor(y);
    z -= std::floor(z);
    double u = fade(x), v = fade(y), w = fade(z);
    int A = p(X) + Y, AA = p(A) + Z, AB = p(A + 1) + Z, B = p(X + 1) + Y, BA = p(B) + Z, BB = p(B + 1) + Z;
    return lerp(w, lerp(v, lerp(u, grad(p(AA), x, y, z), grad(p(BA), x - 1, y, z)), lerp(u, grad(p(AB), x, y - 1, z), grad(p(BB), x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(p(AA + 1), x, y, z - 1), grad(p(BA + 1), x - 1, y, z - 1)),
                     lerp(u, grad(p(AB + 1), x, y - 1, z - 1), grad(p(BB + 1), x - 1, y - 1, z - 1))));
}
}  // namespace reference

// Mean absolute step across the wrap edge divided by the mean interior step (1 = as smooth as inside).
double seam_ratio_x(const ImageF& img) {
    double seam = 0, inner = 0;
    for (int y = 0; y < img.height; ++y) {
        seam += std::abs(img.at(img.width - 1, y) - img.at(0, y));
        for (int x = 0; x + 1 < img.width; ++x) inner += std::abs(img.at(x + 1, y) - img.at(x, y));
    }
    return (seam / img.height) / (inner / (double(img.height) * (img.width - 1)));
}
double seam_ratio_y(const ImageF& img) {
    double seam = 0, inner = 0;
    for (int x = 0; x < img.width; ++x) {
        seam += std::abs(img.at(x, img.height - 1) - img.at(x, 0));
        for (int y = 0; y + 1 < img.height; ++y) inner += std::abs(img.at(x, y + 1) - img.at(x, y));
    }
    return (seam / img.width) / (inner / (double(img.width) * (img.height - 1)));
}

}  // namespace

TEST(Perlin, NoiseEqualsKenPerlinsReferenceAtFixedPoints) {
    const PerlinNoise noise(0);
    // Points with every fractional case: lattice points (0), negatives, the famous (3.14, 42, 7) and large ones.
    const double points[][3] = {{0, 0, 0},        {0.5, 0.5, 0.5},  {3.14, 42, 7},     {-1.25, 2.5, -3.75}, {10.1, 20.2, 30.3},
                                {255.9, 0.1, 1.7}, {256.3, -0.4, 2}, {123.456, 78.9, 0}, {-77.7, -88.8, -99.9}, {1000.01, 2.02, 3.03}};
    for (const auto& pt : points) {
        EXPECT_NEAR(noise.noise(pt[0], pt[1], pt[2]), reference::noise(pt[0], pt[1], pt[2]), 1e-6) << pt[0] << "," << pt[1] << "," << pt[2];
    }
    EXPECT_NEAR(reference::noise(3.14, 42, 7), 0.13691995878400012, 1e-12);  // the value Perlin's Java code prints
    // A dense scan as well: the whole period, off-lattice.
    double worst = 0;
    for (int i = 0; i < 2000; ++i) {
        const double x = i * 0.1371 - 50, y = i * 0.0731 + 3, z = i * 0.0419 - 7;
        worst = std::max(worst, std::abs(noise.noise(x, y, z) - reference::noise(x, y, z)));
    }
    EXPECT_LT(worst, 1e-6);
}

TEST(Perlin, ImageSamplesEqualTheReferenceOnTheZeroPlane) {
    // The image path is float and rearranged per lattice cell; one octave at seed 0 must still be the
    // reference noise at (x*f/w, y*f/w, 0). 1e-6: float rounding of values in [-1,1] stays below it.
    const PerlinNoise noise(0);
    FbmOptions o;
    o.width = o.height = 64;
    o.frequency = 5;
    o.octaves = 1;
    o.tileable = false;
    double worst = 0;
    for (int y = 0; y < 64; y += 3)
        for (int x = 0; x < 64; x += 1) {
            const double ref = reference::noise(x * 5.0 / 64.0, y * 5.0 / 64.0, 0.0);
            worst = std::max(worst, std::abs(double(perlin_fbm_sample(noise, o, x, y)) - ref));
        }
    EXPECT_LT(worst, 1e-6);
}

TEST(Perlin, FbmSumsOctavesWithGain) {
    // Octave 0 unshifted: the two-octave sum minus octave 0 is the second octave at half amplitude, so
    // it stays within gain * max|noise| (<= 1 for improved noise).
    const PerlinNoise noise(0);
    FbmOptions one, two;
    one.width = two.width = one.height = two.height = 32;
    one.octaves = 1;
    two.octaves = 2;
    one.tileable = two.tileable = false;
    double diff_max = 0, diff_sum = 0;
    for (int x = 0; x < 32; ++x) {
        const double d = perlin_fbm_sample(noise, two, x, 7) - perlin_fbm_sample(noise, one, x, 7);
        diff_max = std::max(diff_max, std::abs(d));
        diff_sum += std::abs(d);
    }
    EXPECT_LE(diff_max, 0.5);
    EXPECT_GT(diff_sum, 0.0);  // the second octave does contribute
}

TEST(Perlin, TileableFbmIsSeamlessAndPlainIsNot) {
    FbmOptions o;
    o.width = o.height = 128;
    o.frequency = 3;
    o.octaves = 5;
    o.seed = 7;
    const ImageF tiled = perlin_fbm(o);
    // Seamless: the step across the wrap is like any interior step (a ratio near 1; 1.6 allows for noise).
    EXPECT_LT(seam_ratio_x(tiled), 1.6);
    EXPECT_LT(seam_ratio_y(tiled), 1.6);
    o.tileable = false;
    o.frequency = 3.3;
    const ImageF plain = perlin_fbm(o);
    EXPECT_GT(seam_ratio_x(plain), 5.0);  // the test can fail: a non-tileable map shows a seam
}

TEST(Perlin, NormalizedOutputSpansExactlyZeroToOne) {
    FbmOptions o;
    o.width = o.height = 64;
    const ImageF img = perlin_fbm(o);
    const auto [lo, hi] = std::minmax_element(img.pixels.begin(), img.pixels.end());
    EXPECT_EQ(*lo, 0.0f);
    EXPECT_EQ(*hi, 1.0f);
}

TEST(Generators, SameSeedSameFloatsOnEveryRunAndThreadCount) {
    FbmOptions f;
    f.width = f.height = 96;
    f.octaves = 6;
    f.seed = 12345;
    DiamondSquareOptions d;
    d.width = 100;
    d.height = 70;
    d.seed = 99;
    BrickOptions b;
    b.width = b.height = 96;
    b.seed = 3;
    const ImageF f1 = perlin_fbm(f), d1 = diamond_square(d), b1 = bricks(b);
    ImageF f2, d2, b2;
    {
        tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
        f2 = perlin_fbm(f);
        d2 = diamond_square(d);
        b2 = bricks(b);
    }
    EXPECT_EQ(f1.pixels, f2.pixels);
    EXPECT_EQ(d1.pixels, d2.pixels);
    EXPECT_EQ(b1.pixels, b2.pixels);
    EXPECT_EQ(perlin_fbm(f).pixels, f1.pixels);
    EXPECT_EQ(diamond_square(d).pixels, d1.pixels);
    // And different seeds give different maps.
    f.seed = 12346;
    d.seed = 100;
    EXPECT_NE(perlin_fbm(f).pixels, f1.pixels);
    EXPECT_NE(diamond_square(d).pixels, d1.pixels);
}

TEST(DiamondSquare, AnySizeAndTileableWraps) {
    DiamondSquareOptions d;
    d.width = 37;
    d.height = 53;
    const ImageF odd = diamond_square(d);
    EXPECT_EQ(odd.width, 37);
    EXPECT_EQ(odd.height, 53);
    d.width = d.height = 128;
    d.tileable = true;
    d.roughness = 0.6;
    const ImageF t = diamond_square(d);
    EXPECT_LT(seam_ratio_x(t), 1.6);
    EXPECT_LT(seam_ratio_y(t), 1.6);
    d.width = 100;
    EXPECT_THROW(diamond_square(d), relief::Error);
}

TEST(Bricks, MortarIsLowBrickTopsHighAndRowsAreOffset) {
    BrickOptions b;
    b.width = b.height = 128;
    b.rows = 4;
    b.columns = 2;
    b.variation = 0;
    const ImageF img = bricks(b);
    // Brick centre (row 0: x 32, y 16) is at the top; the joint between rows (y = 32) is mortar.
    EXPECT_NEAR(img.at(32, 16), 1.0f, 1e-6f);
    EXPECT_NEAR(img.at(10, 31), 1.0f - float(b.mortar_depth), 1e-6f);
    // Row 1 is shifted half a brick: its vertical joint is at x = 32 where row 0 has a brick centre.
    EXPECT_NEAR(img.at(31, 48), 1.0f - float(b.mortar_depth), 1e-6f);
    EXPECT_NEAR(img.at(0, 48), 1.0f, 1e-6f);
    // Even rows: the pattern tiles.
    EXPECT_LT(seam_ratio_y(img), 1.0);  // the top and bottom rows are both mortar
}

TEST(Generators, SameSeedSameBytesAcrossRunsAndBuilds) {
    // FNV-1a of the float bytes, recorded once (dev and ci builds agree: no fast-math, no FMA contraction
    // in baseline x86-64 code). A change here means saved maps would differ from before: regenerate only
    // on purpose.
    auto fnv = [](const ImageF& img) RELIEF_INTENDED_WRAP {
        std::uint64_t h = 1469598103934665603ull;
        const auto* p = reinterpret_cast<const unsigned char*>(img.pixels.data());
        for (size_t i = 0; i < img.pixels.size() * sizeof(float); ++i) h = (h ^ p[i]) * 1099511628211ull;
        return h;
    };
    FbmOptions f;
    f.width = f.height = 64;
    f.octaves = 5;
    f.seed = 42;
    DiamondSquareOptions d;
    d.width = d.height = 64;
    d.seed = 42;
    BrickOptions b;
    b.width = b.height = 64;
    b.seed = 42;
    EXPECT_EQ(fnv(perlin_fbm(f)), 0x49a6b909ce56c3d6ull);
    EXPECT_EQ(fnv(diamond_square(d)), 0xd048514b6e308250ull);
    EXPECT_EQ(fnv(bricks(b)), 0xbff4ffbd95fca97bull);
}
