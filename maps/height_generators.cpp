// SPDX-License-Identifier: MIT
#include "maps/height_generators.h"

#include "core/error.h"
#include "core/intended_wrap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace relief::maps {

namespace {

// Ken Perlin's permutation from the reference implementation of improved noise.
constexpr std::uint8_t kPerlinPermutation[256] = {
    151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,   225, 140, 36,  103, 30,  69,  142,
    8,   99,  37,  240, 21,  10,  23,  190, 6,   148, 247, 120, 234, 75,  0,   26,  197, 62,  94,  252, 219, 203,
    117, 35,  11,  32,  57,  177, 33,  88,  237, 149, 56,  87,  174, 20,  125, 136, 171, 168, 68,  175, 74,  165,
    71,  134, 139, 48,  27,  166, 77,  146, 158, 231, 83,  111, 229, 122, 60,  211, 133, 230, 220, 105, 92,  41,
    55,  46,  245, 40,  244, 102, 143, 54,  65,  25,  63,  161, 1,   216, 80,  73,  209, 76,  132, 187, 208, 89,
    18,  169, 200, 196, 135, 130, 116, 188, 159, 86,  164, 100, 109, 198, 173, 186, 3,   64,  52,  217, 226, 250,
    124, 123, 5,   202, 38,  147, 118, 126, 255, 82,  85,  212, 207, 206, 59,  227, 47,  16,  58,  17,  182, 189,
    28,  42,  223, 183, 170, 213, 119, 248, 152, 2,   44,  154, 163, 70,  221, 153, 101, 155, 167, 43,  172, 9,
    129, 22,  39,  253, 19,  98,  108, 110, 79,  113, 224, 232, 178, 185, 112, 104, 218, 246, 97,  228, 251, 34,
    242, 193, 238, 210, 144, 12,  191, 179, 162, 241, 81,  51,  145, 235, 249, 14,  239, 107, 49,  192, 214, 31,
    181, 199, 106, 157, 184, 84,  204, 176, 115, 121, 50,  45,  127, 4,   150, 254, 138, 236, 205, 93,  222, 114,
    67,  29,  24,  72,  243, 141, 128, 195, 78,  66,  215, 61,  156, 180};

inline double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
inline double lerp(double t, double a, double b) { return a + t * (b - a); }
inline double grad(int hash, double x, double y, double z) {
    const int h = hash & 15;
    const double u = h < 8 ? x : y;
    const double v = h < 4 ? y : (h == 12 || h == 14) ? x : z;
    return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}
// grad(hash, x, y, 0) = gx*x + gy*y: the coefficients, for the z = 0 slice the images use.
inline void grad2(int hash, float& gx, float& gy) {
    gx = float(grad(hash, 1, 0, 0));
    gy = float(grad(hash, 0, 1, 0));
}
inline int wrap_index(long long i, int period) {
    long long m = i % period;
    if (m < 0) m += period;
    return int(m) & 255;
}

void check_size(const char* what, int w, int h) {
    if (w < 1 || h < 1 || w > 16384 || h > 16384) {
        throw Error(std::string(what) + ": size " + std::to_string(w) + "x" + std::to_string(h) + " is out of range [1, 16384]");
    }
}

// Stretches values to [0,1]; a constant image becomes 0.5.
void stretch_to_unit(ImageF& img) {
    if (img.pixels.empty()) return;
    const auto [lo, hi] = std::minmax_element(img.pixels.begin(), img.pixels.end());
    const float a = *lo, b = *hi;
    const float scale = b > a ? 1.0f / (b - a) : 0.0f;
    for (float& v : img.pixels) v = scale > 0 ? (v - a) * scale : 0.5f;
}

struct OctavePlan {
    double frequency;  // cells across the width
    double amplitude;
    int period;        // lattice period in cells (256 when not tileable)
    int shift_x, shift_y;  // whole-cell offsets from the seed
};

RELIEF_INTENDED_WRAP std::vector<OctavePlan> plan_octaves(const FbmOptions& o) {  // the seed's product wraps
    std::vector<OctavePlan> plan;
    double f = o.frequency, a = 1;
    for (int i = 0; i < o.octaves; ++i) {
        OctavePlan p{};
        p.amplitude = a;
        if (o.tileable) {
            const double cells = std::max(1.0, std::round(f));
            p.frequency = cells;
            // The lattice wraps every `cells` columns; vertically the image spans cells*h/w cells.
            p.period = int(std::min(cells, double(1 << 30)));
        } else {
            p.frequency = f;
            p.period = 256;
        }
        const std::uint64_t h = mix_bits(o.seed * 0x9E3779B97F4A7C15ull + std::uint64_t(i));
        p.shift_x = i == 0 ? 0 : int(h & 0xffff);
        p.shift_y = i == 0 ? 0 : int((h >> 16) & 0xffff);
        plan.push_back(p);
        f *= o.lacunarity;
        a *= o.gain;
    }
    return plan;
}

// One row of one octave, added into `row` (width floats) times the amplitude. Coefficients per lattice cell
// make the inner loop a few multiply-adds: on the z = 0 plane the noise is P + u*(Q - P) with P, Q linear
// in the cell-local x (see noise() for the reference form this rearranges).
void add_octave_row(const std::array<std::uint8_t, 512>& p, const OctavePlan& oct, int width, int height_cells_period,
                    int y, float* row, std::vector<float>& coeffs) {
    const double cell = double(width) / oct.frequency;  // pixels per cell
    const double ny = double(y) / cell;
    const double fyf = std::floor(ny);
    const float fy = float(ny - fyf);
    const float v = float(fade(fy));
    const int Y = wrap_index((long long)fyf + oct.shift_y, height_cells_period);
    const int Y1 = wrap_index((long long)fyf + 1 + oct.shift_y, height_cells_period);
    const int cells = int(std::ceil(double(width) / cell)) + 1;
    coeffs.resize(size_t(cells) * 4);
    for (int c = 0; c < cells; ++c) {
        const int X = wrap_index((long long)c + oct.shift_x, oct.period);
        const int X1 = wrap_index((long long)c + 1 + oct.shift_x, oct.period);
        // The reference's hashing, with Z = 0 and the wrapped lattice indices.
        const int aa = p[size_t(p[size_t(X)] + Y)], ab = p[size_t(p[size_t(X)] + Y1)];
        const int ba = p[size_t(p[size_t(X1)] + Y)], bb = p[size_t(p[size_t(X1)] + Y1)];
        float gx00, gy00, gx10, gy10, gx01, gy01, gx11, gy11;
        grad2(p[size_t(aa)], gx00, gy00);
        grad2(p[size_t(ba)], gx10, gy10);
        grad2(p[size_t(ab)], gx01, gy01);
        grad2(p[size_t(bb)], gx11, gy11);
        // Corner dots as linear functions of fx: a00 = gx00*fx + gy00*fy, a10 = gx10*(fx-1) + gy10*fy, ...
        const float a00_0 = gy00 * fy, a00_1 = gx00;
        const float a10_0 = gy10 * fy - gx10, a10_1 = gx10;
        const float a01_0 = gy01 * (fy - 1), a01_1 = gx01;
        const float a11_0 = gy11 * (fy - 1) - gx11, a11_1 = gx11;
        // P = lerp(v, a00, a01), Q = lerp(v, a10, a11)
        float* k = &coeffs[size_t(c) * 4];
        k[0] = a00_0 + v * (a01_0 - a00_0);
        k[1] = a00_1 + v * (a01_1 - a00_1);
        k[2] = a10_0 + v * (a11_0 - a10_0);
        k[3] = a10_1 + v * (a11_1 - a10_1);
    }
    const float amp = float(oct.amplitude);
    const double inv_cell = 1.0 / cell;
    for (int x = 0; x < width; ++x) {
        const double nx = double(x) * inv_cell;
        const int c = int(nx);
        const float fx = float(nx - double(c));
        const float* k = &coeffs[size_t(c) * 4];
        const float u = fx * fx * fx * (fx * (fx * 6.0f - 15.0f) + 10.0f);
        const float P = k[0] + k[1] * fx;
        const float Q = k[2] + k[3] * fx;
        row[x] += amp * (P + u * (Q - P));
    }
}

int vertical_period(const FbmOptions& o, const OctavePlan& oct) {
    if (!o.tileable) return 256;
    // Cells are square: the height spans frequency*height/width cells; tiling vertically needs a whole number.
    const double cells = oct.frequency * double(o.height) / double(o.width);
    return std::max(1, int(std::lround(cells)));
}

void check_fbm(const FbmOptions& o) {
    check_size("perlin", o.width, o.height);
    if (!(o.frequency > 0 && o.frequency <= 4096)) throw Error("perlin: frequency is out of range (0, 4096]");
    check_value(fbm_octaves_param(), o.octaves, "perlin: ");
    if (!(o.lacunarity >= 1 && o.lacunarity <= 4)) throw Error("perlin: lacunarity is out of range [1, 4]");
    if (!(o.gain > 0 && o.gain <= 1)) throw Error("perlin: gain is out of range (0, 1]");
}

}  // namespace

RELIEF_INTENDED_WRAP std::uint64_t mix_bits(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

PerlinNoise::PerlinNoise(std::uint64_t seed) {
    std::array<std::uint8_t, 256> p{};
    if (seed == 0) {
        std::copy(std::begin(kPerlinPermutation), std::end(kPerlinPermutation), p.begin());
    } else {
        std::iota(p.begin(), p.end(), std::uint8_t(0));
        std::uint64_t state = seed;
        for (int i = 255; i > 0; --i) {  // Fisher-Yates with our own generator: identical on every platform
            state = mix_bits(state);
            std::swap(p[size_t(i)], p[size_t(state % std::uint64_t(i + 1))]);
        }
    }
    for (size_t i = 0; i < 512; ++i) perm_[i] = p[i & 255];
}

double PerlinNoise::noise(double x, double y, double z, int period) const {
    const auto& p = perm_;
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    const int X = wrap_index((long long)fx, period), Y = wrap_index((long long)fy, period), Z = wrap_index((long long)fz, period);
    const int X1 = wrap_index((long long)fx + 1, period), Y1 = wrap_index((long long)fy + 1, period),
              Z1 = wrap_index((long long)fz + 1, period);
    x -= fx;
    y -= fy;
    z -= fz;
    const double u = fade(x), v = fade(y), w = fade(z);
    // With period 256, X1 = X+1 & 255 and p[X+1] of the doubled table agree, as do the Z+1 lookups.
    auto h = [&](int xi, int yi, int zi) { return int(p[size_t(p[size_t(p[size_t(xi)] + yi)] + zi)]); };
    return lerp(w,
                lerp(v, lerp(u, grad(h(X, Y, Z), x, y, z), grad(h(X1, Y, Z), x - 1, y, z)),
                     lerp(u, grad(h(X, Y1, Z), x, y - 1, z), grad(h(X1, Y1, Z), x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(h(X, Y, Z1), x, y, z - 1), grad(h(X1, Y, Z1), x - 1, y, z - 1)),
                     lerp(u, grad(h(X, Y1, Z1), x, y - 1, z - 1), grad(h(X1, Y1, Z1), x - 1, y - 1, z - 1))));
}

float perlin_fbm_sample(const PerlinNoise& noise, const FbmOptions& options, int x, int y) {
    float sum = 0;
    std::vector<float> coeffs;
    std::vector<float> row(size_t(options.width), 0.0f);
    for (const OctavePlan& oct : plan_octaves(options)) {
        std::fill(row.begin(), row.end(), 0.0f);
        add_octave_row(noise.permutation(), oct, options.width, vertical_period(options, oct), y, row.data(), coeffs);
        sum += row[size_t(x)];
    }
    return sum;
}

ImageF perlin_fbm(const FbmOptions& o, const ProgressFn& progress) {
    check_fbm(o);
    const PerlinNoise noise(o.seed);
    const std::vector<OctavePlan> plan = plan_octaves(o);
    double amp_sum = 0;
    for (const OctavePlan& p : plan) amp_sum += p.amplitude;
    ImageF out(o.width, o.height, 1);
    for_rows(o.height, progress, [&](int y0, int y1) {
        std::vector<float> coeffs;
        for (int y = y0; y < y1; ++y) {
            float* row = &out.pixels[size_t(y) * size_t(o.width)];
            for (const OctavePlan& oct : plan) add_octave_row(noise.permutation(), oct, o.width, vertical_period(o, oct), y, row, coeffs);
        }
    });
    if (o.normalize) {
        stretch_to_unit(out);
    } else {
        const float s = float(0.5 / amp_sum);
        for (float& v : out.pixels) v = std::clamp(0.5f + s * v, 0.0f, 1.0f);
    }
    return out;
}

ImageF diamond_square(const DiamondSquareOptions& o, const ProgressFn& progress) {
    check_size("diamond-square", o.width, o.height);
    if (!(o.roughness > 0 && o.roughness <= 1)) throw Error("diamond-square: roughness is out of range (0, 1]");
    int n = 1;
    while (n < std::max(o.width, o.height)) n *= 2;
    if (o.tileable && (o.width != o.height || o.width != n)) {
        throw Error("diamond-square: tileable needs a square power-of-two size, got " + std::to_string(o.width) + "x" +
                    std::to_string(o.height));
    }
    if (n < 2) n = 2;
    const int m = o.tileable ? n : n + 1;  // grid side
    std::vector<float> g(size_t(m) * size_t(m), 0.0f);
    auto at = [&](int x, int y) -> float& {
        if (o.tileable) {
            x = ((x % n) + n) % n;
            y = ((y % n) + n) % n;
        }
        return g[size_t(y) * size_t(m) + size_t(x)];
    };
    // Random offset in [-1,1] from (seed, x, y): order-free, so every pass can run in parallel.
    auto rnd = [&](int x, int y) {
        const std::uint64_t h = mix_bits(mix_bits(o.seed ^ 0xD1B54A32D192ED03ull) ^ (std::uint64_t(std::uint32_t(x)) << 32 | std::uint32_t(y)));
        return float(double(h >> 11) * (1.0 / 9007199254740992.0) * 2.0 - 1.0);
    };
    if (o.tileable) {
        at(0, 0) = rnd(0, 0);
    } else {
        at(0, 0) = rnd(0, 0);
        at(n, 0) = rnd(n, 0);
        at(0, n) = rnd(0, n);
        at(n, n) = rnd(n, n);
    }
    float amp = 1.0f;
    int levels = 0;
    for (int s = n; s > 1; s /= 2) ++levels;
    int level = 0;
    for (int step = n; step > 1; step /= 2, ++level) {
        const int half = step / 2;
        amp *= float(o.roughness);
        const ProgressFn part = sub_progress(progress, float(level) / float(levels), float(level + 1) / float(levels));
        const int cells = n / step;
        // Diamond: centres of squares.
        for_rows(cells, sub_progress(part, 0.0f, 0.5f), [&](int r0, int r1) {
            for (int r = r0; r < r1; ++r)
                for (int c = 0; c < cells; ++c) {
                    const int x = c * step + half, y = r * step + half;
                    const float avg = 0.25f * (at(x - half, y - half) + at(x + half, y - half) + at(x - half, y + half) + at(x + half, y + half));
                    at(x, y) = avg + amp * rnd(x, y);
                }
        });
        // Square: edge midpoints; rows alternate between offset and aligned points.
        const int point_rows = o.tileable ? 2 * cells : 2 * cells + 1;
        for_rows(point_rows, sub_progress(part, 0.5f, 1.0f), [&](int r0, int r1) {
            for (int r = r0; r < r1; ++r) {
                const int y = r * half;
                for (int x = (r % 2 == 0) ? half : 0; x < (o.tileable ? n : n + 1); x += step) {
                    float sum = 0;
                    int count = 0;
                    const int nx[4] = {x - half, x + half, x, x};
                    const int ny[4] = {y, y, y - half, y + half};
                    for (int k = 0; k < 4; ++k) {
                        if (!o.tileable && (nx[k] < 0 || nx[k] > n || ny[k] < 0 || ny[k] > n)) continue;
                        sum += at(nx[k], ny[k]);
                        ++count;
                    }
                    at(x, y) = sum / float(count) + amp * rnd(x, y);
                }
            }
        });
    }
    ImageF out(o.width, o.height, 1);
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) out.at(x, y) = g[size_t(y) * size_t(m) + size_t(x)];
    stretch_to_unit(out);
    return out;
}

ImageF bricks(const BrickOptions& o, const ProgressFn& progress) {
    check_size("bricks", o.width, o.height);
    if (o.rows < 1 || o.rows > 1024 || o.columns < 1 || o.columns > 1024) throw Error("bricks: rows/columns are out of range [1, 1024]");
    ImageF out(o.width, o.height, 1);
    const double brick_h = double(o.height) / o.rows;  // pixels
    const double brick_w = double(o.width) / o.columns;
    const double half_mortar = 0.5 * o.mortar * brick_h;
    const double bevel = std::max(1e-6, o.bevel * brick_h);
    const double mortar_h = 1.0 - o.mortar_depth;
    for_rows(o.height, progress, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
            const double vy = (y + 0.5) / brick_h;
            const int row = int(std::floor(vy));
            const double fv = vy - row;
            for (int x = 0; x < o.width; ++x) {
                double ux = (x + 0.5) / brick_w + ((row & 1) ? o.offset : 0.0);
                const double cu = std::floor(ux);
                const double fu = ux - cu;
                const int col = int(((long long)cu % o.columns + o.columns) % o.columns);
                const double d = std::min(std::min(fu, 1 - fu) * brick_w, std::min(fv, 1 - fv) * brick_h);
                double h = mortar_h;
                if (d > half_mortar) {
                    const double t = std::min(1.0, (d - half_mortar) / bevel);
                    const double round = std::sqrt(t * (2 - t));  // quarter-circle profile
                    const std::uint64_t id = mix_bits(o.seed ^ (std::uint64_t(std::uint32_t(row % o.rows)) << 32 | std::uint32_t(col)));
                    const double top = 1.0 - o.variation * o.mortar_depth * double(id >> 11) * (1.0 / 9007199254740992.0);
                    h = mortar_h + (top - mortar_h) * round;
                }
                out.at(x, y) = float(h);
            }
        }
    });
    return out;
}

}  // namespace relief::maps
