// SPDX-License-Identifier: MIT
#pragma once
// RELIEF_INTENDED_WRAP marks a function whose unsigned arithmetic wraps on purpose (hashes, seeds, RNGs), so
// clang's -fsanitize=unsigned-integer-overflow (well-defined C++, but almost always a bug elsewhere) does
// not report it. Other compilers have no such check: it expands to nothing there.
#if defined(__clang__)
#define RELIEF_INTENDED_WRAP __attribute__((no_sanitize("unsigned-integer-overflow")))
#else
#define RELIEF_INTENDED_WRAP
#endif
