// SPDX-License-Identifier: MIT
#pragma once
// Progress and cancellation for long map operations, and the one parallel row loop they all use.
// A caller passes a ProgressFn; it is called from the calling thread only (never from a TBB worker), with
// the fraction done in [0,1]; returning false cancels: the running operation stops at the next row block and
// throws relief::Cancelled (core/cancel.h). The viewer runs jobs in the background and cancels through this return value.
#include "core/cancel.h"

#include <functional>

namespace relief::maps {

/// Progress callback: fraction in [0,1]; return false to cancel the operation.
using ProgressFn = std::function<bool(float fraction)>;

/// A ProgressFn that maps [0,1] onto [begin,end] of `outer` (for operations made of several passes).
/// Returns an empty function when `outer` is empty.
ProgressFn sub_progress(const ProgressFn& outer, float begin, float end);

/// Calls body(y_begin, y_end) for blocks of rows in parallel (TBB). Reports progress from the calling thread
/// and throws Cancelled if the callback asked to stop. `progress` may be empty.
void for_rows(int height, const ProgressFn& progress, const std::function<void(int y_begin, int y_end)>& body);

/// Reports `fraction` to `progress` (if any) and throws Cancelled when it returns false.
void report(const ProgressFn& progress, float fraction);

}  // namespace relief::maps
