// SPDX-License-Identifier: MIT
#pragma once
// Frame-time history for the profiler graph and per-pane costs with the source of each number: "GPU timer"
// where GL_TIME_ELAPSED is trustworthy, "CPU clock + glFinish" on software rasterisers (llvmpipe's timer
// queries measure only command submission, see docs/ARCHITECTURE.md).
#include <array>
#include <cstddef>
#include <string>

namespace relief::viewer {

class FrameHistory {
public:
    static constexpr size_t kCapacity = 240;
    void add(float milliseconds);
    size_t size() const { return count_; }
    /// Oldest first, i in [0, size()).
    float at(size_t i) const { return values_[(start() + i) % kCapacity]; }
    float average() const;
    float max() const;
    float last() const { return count_ ? at(count_ - 1) : 0.0f; }
    /// Values oldest first into `out` (size kCapacity), for ImGui::PlotLines; returns size().
    size_t copy_to(std::array<float, kCapacity>& out) const;

private:
    size_t start() const { return count_ < kCapacity ? 0 : next_; }
    std::array<float, kCapacity> values_{};
    size_t next_ = 0, count_ = 0;
};

/// Exponentially smoothed cost so labels do not flicker; the first sample sets it.
struct SmoothedCost {
    float milliseconds = 0.0f;
    bool valid = false;
    void add(float ms) {
        milliseconds = valid ? 0.8f * milliseconds + 0.2f * ms : ms;
        valid = true;
    }
};

}  // namespace relief::viewer
