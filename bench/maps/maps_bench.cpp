// SPDX-License-Identifier: MIT
// Google Benchmark cases for maps/ (docs/BENCHMARKS.md, "Map generators"). Run:
//   cmake --preset bench && cmake --build build-bench -j2 && build-bench/bench/maps/bench_maps
#include "bench/maps/maps_peers.h"

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

using namespace relief;

namespace {

const maps::ImageF& height4096() {
    static const maps::ImageF h = bench::make_height(bench::kNormalSize);
    return h;
}

void BM_SobelNormal_Relief(benchmark::State& state) {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
    const maps::ImageF& h = height4096();
    maps::Image8 out;
    bench::relief_sobel(h, out);  // warm: allocate once
    for (auto _ : state) {
        bench::relief_sobel(h, out);
        benchmark::DoNotOptimize(out.pixels.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(h.pixels.size() * sizeof(float)));
}
void BM_SobelNormal_OpenCV(benchmark::State& state) {
    const maps::ImageF& h = height4096();
    const cv::Mat m(h.height, h.width, CV_32F, const_cast<float*>(h.pixels.data()));
    bench::OpenCvSobel cv_sobel;
    cv_sobel.run(m);
    for (auto _ : state) {
        cv_sobel.run(m);
        benchmark::DoNotOptimize(cv_sobel.out.data);
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(h.pixels.size() * sizeof(float)));
}
void BM_Memcpy_HeightBytes(benchmark::State& state) {
    const maps::ImageF& h = height4096();
    std::vector<float> dst(h.pixels.size());
    for (auto _ : state) {
        std::memcpy(dst.data(), h.pixels.data(), h.pixels.size() * sizeof(float));
        benchmark::DoNotOptimize(dst.data());
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(h.pixels.size() * sizeof(float)));
}
void BM_Fbm8_Relief(benchmark::State& state) {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(bench::relief_fbm(bench::kFbmSize).pixels.data());
}
void BM_Fbm8_libnoise(benchmark::State& state) {
    std::vector<float> out;
    for (auto _ : state) {
        bench::libnoise_fbm(out, bench::kFbmSize);
        benchmark::DoNotOptimize(out.data());
    }
}

}  // namespace

BENCHMARK(BM_SobelNormal_Relief)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SobelNormal_OpenCV)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Memcpy_HeightBytes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Fbm8_Relief)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Fbm8_libnoise)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

BENCHMARK_MAIN();
