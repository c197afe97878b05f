// SPDX-License-Identifier: MIT
#include "app/viewer/frame_stats.h"

#include <algorithm>

namespace relief::viewer {

void FrameHistory::add(float ms) {
    values_[next_] = ms;
    next_ = (next_ + 1) % kCapacity;
    count_ = std::min(count_ + 1, kCapacity);
}

float FrameHistory::average() const {
    if (!count_) return 0.0f;
    double sum = 0.0;
    for (size_t i = 0; i < count_; ++i) sum += at(i);
    return float(sum / double(count_));
}

float FrameHistory::max() const {
    float m = 0.0f;
    for (size_t i = 0; i < count_; ++i) m = std::max(m, at(i));
    return m;
}

size_t FrameHistory::copy_to(std::array<float, kCapacity>& out) const {
    for (size_t i = 0; i < count_; ++i) out[i] = at(i);
    return count_;
}

}  // namespace relief::viewer
