// SPDX-License-Identifier: MIT
#pragma once
// The work each benchmark compares, written once for both bench programs: Relief's Sobel height -> RGB8
// normal map, the same work as an OpenCV cv::Sobel pipeline, a memcpy of the input bytes, Relief's fBm and
// libnoise's Perlin fBm.
#include "maps/height_generators.h"
#include "maps/normal_maps.h"

#include <noise.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>
#include <vector>

namespace relief::bench {

constexpr int kNormalSize = 4096;
constexpr int kFbmSize = 2048;
constexpr int kFbmOctaves = 8;
constexpr float kStrength = 4.0f;

inline maps::ImageF make_height(int size) {
    maps::FbmOptions o;
    o.width = o.height = size;
    o.octaves = 6;
    return maps::perlin_fbm(o);
}

/// Relief: one fused pass, float heights in, RGB8 out (output buffer reused across calls).
inline void relief_sobel(const maps::ImageF& h, maps::Image8& out) {
    maps::NormalOptions o;
    o.strength = kStrength;
    maps::height_to_normal_map8(h, o, out);
}

/// The same result with OpenCV: cv::Sobel for both derivatives (scaled by 1/8 and -strength, replicated
/// borders), length, normalise, and one convertTo to 8-bit with n*127 + 128 into a 3-channel image.
/// The Mats are members so repeated calls reuse their buffers, as relief_sobel does.
struct OpenCvSobel {
    cv::Mat gx, gy, len, nx, ny, merged, out;
    void run(const cv::Mat& h) {
        cv::Sobel(h, gx, CV_32F, 1, 0, 3, -kStrength / 8.0, 0, cv::BORDER_REPLICATE);
        cv::Sobel(h, gy, CV_32F, 0, 1, 3, kStrength / 8.0, 0, cv::BORDER_REPLICATE);  // rows go down: +v is -row
        cv::magnitude(gx, gy, len);          // sqrt(gx^2 + gy^2)
        cv::multiply(len, len, len);
        len += 1.0;
        cv::sqrt(len, len);
        cv::divide(1.0, len, len);           // nz = 1/|(-s gx, -s gy, 1)|
        cv::multiply(gx, len, nx);
        cv::multiply(gy, len, ny);
        const cv::Mat channels[3] = {nx, ny, len};
        cv::merge(channels, 3, merged);
        merged.convertTo(out, CV_8UC3, 127.0, 128.0);
    }
};

/// libnoise's Perlin module with the same octaves, lacunarity 2 and persistence (gain) 0.5, sampled on the
/// z = 0 plane like Relief's generator (libnoise's NoiseMapBuilderPlane does the same).
inline void libnoise_fbm(std::vector<float>& out, int size) {
    noise::module::Perlin perlin;
    perlin.SetOctaveCount(kFbmOctaves);
    perlin.SetFrequency(4.0);
    perlin.SetLacunarity(2.0);
    perlin.SetPersistence(0.5);
    out.resize(size_t(size) * size_t(size));
    const double step = 1.0 / size;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) out[size_t(y) * size_t(size) + size_t(x)] = float(perlin.GetValue(x * step, y * step, 0.0));
}

inline maps::ImageF relief_fbm(int size) {
    maps::FbmOptions o;
    o.width = o.height = size;
    o.octaves = kFbmOctaves;
    o.frequency = 4;
    return maps::perlin_fbm(o);
}

}  // namespace relief::bench
