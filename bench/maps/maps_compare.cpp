// SPDX-License-Identifier: MIT
// Side by side: each case and its peer run alternately, N times, in one process; prints medians and the
// ratios the targets name (docs/BENCHMARKS.md). Run: build-bench/bench/maps/bench_maps_compare [repetitions]
#include "bench/maps/maps_peers.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>

using namespace relief;

namespace {
double time_ms(const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
    const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 9;
    std::printf("threads available to TBB: %d, OpenCV threads: %d, repetitions: %d\n", tbb::info::default_concurrency(),
                cv::getNumThreads(), reps);

    // --- Sobel height -> RGB8 normal map, 4096^2 ---
    const maps::ImageF h = bench::make_height(bench::kNormalSize);
    const cv::Mat m(h.height, h.width, CV_32F, const_cast<float*>(h.pixels.data()));
    maps::Image8 ours;
    bench::OpenCvSobel peer;
    std::vector<float> copy(h.pixels.size());
    bench::relief_sobel(h, ours);
    peer.run(m);
    std::vector<double> t_ours, t_ours1, t_cv, t_copy;
    for (int i = 0; i < reps; ++i) {
        t_ours.push_back(time_ms([&] { bench::relief_sobel(h, ours); }));
        {
            tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
            t_ours1.push_back(time_ms([&] { bench::relief_sobel(h, ours); }));
        }
        t_cv.push_back(time_ms([&] { peer.run(m); }));
        t_copy.push_back(time_ms([&] { std::memcpy(copy.data(), h.pixels.data(), h.pixels.size() * sizeof(float)); }));
    }
    // Same work: the two outputs must agree (+-1 code: float rounding, OpenCV's saturate_cast rounds half to even).
    int worst = 0;
    for (size_t i = 0; i < ours.pixels.size(); ++i) worst = std::max(worst, std::abs(int(ours.pixels[i]) - int(peer.out.data[i])));
    const double a = median(t_ours), a1 = median(t_ours1), b = median(t_cv), c = median(t_copy);
    std::printf("sobel 4096^2 float->RGB8: relief %.1f ms (1 thread %.1f ms), opencv %.1f ms, memcpy(64 MiB, 1 thread) %.1f ms | "
                "opencv/relief %.2fx (target >= 4), relief/memcpy %.2fx (target <= 2; 1 thread %.2fx) | max code difference %d\n",
                a, a1, b, c, b / a, a / c, a1 / c, worst);

    // --- fBm, 8 octaves, 2048^2 ---
    std::vector<double> t1, t2, tn;
    std::vector<float> ln;
    for (int i = 0; i < std::max(1, reps / 3); ++i) {
        {
            tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
            t1.push_back(time_ms([&] { bench::relief_fbm(bench::kFbmSize); }));
        }
        {
            tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
            t2.push_back(time_ms([&] { bench::relief_fbm(bench::kFbmSize); }));
        }
        tn.push_back(time_ms([&] { bench::libnoise_fbm(ln, bench::kFbmSize); }));
    }
    const double f1 = median(t1), f2 = median(t2), fn = median(tn);
    std::printf("fbm 8 octaves 2048^2: relief 1 thread %.1f ms, 2 threads %.1f ms, libnoise (1 thread) %.1f ms | "
                "libnoise/relief(1 thread) %.2fx (target >= 2), libnoise/relief(2 threads) %.2fx\n",
                f1, f2, fn, fn / f1, fn / f2);
    return 0;
}
