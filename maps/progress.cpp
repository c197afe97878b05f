// SPDX-License-Identifier: MIT
#include "maps/progress.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <thread>

namespace relief::maps {

ProgressFn sub_progress(const ProgressFn& outer, float begin, float end) {
    if (!outer) return {};
    return [outer, begin, end](float f) { return outer(begin + (end - begin) * std::clamp(f, 0.0f, 1.0f)); };
}

void report(const ProgressFn& progress, float fraction) {
    if (progress && !progress(fraction)) throw Cancelled();
}

void for_rows(int height, const ProgressFn& progress, const std::function<void(int, int)>& body) {
    if (height <= 0) return;
    std::atomic<int> rows_done{0};
    std::atomic<bool> cancelled{false};
    const std::thread::id caller = std::this_thread::get_id();
    // Blocks of a few rows: enough work per task to hide TBB's overhead, enough tasks to balance 2+ cores.
    const int grain = std::max(1, height / 64);
    tbb::parallel_for(tbb::blocked_range<int>(0, height, grain), [&](const tbb::blocked_range<int>& r) {
        if (cancelled.load(std::memory_order_relaxed)) return;
        body(r.begin(), r.end());
        const int done = rows_done.fetch_add(int(r.size()), std::memory_order_relaxed) + int(r.size());
        if (progress && std::this_thread::get_id() == caller) {
            if (!progress(float(done) / float(height))) cancelled.store(true, std::memory_order_relaxed);
        }
    });
    if (cancelled.load()) throw Cancelled();
    report(progress, 1.0f);
}

}  // namespace relief::maps
