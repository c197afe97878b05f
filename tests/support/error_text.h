// SPDX-License-Identifier: MIT
#pragma once
// The message of the relief::Error that `f` throws, or "(no error)": for tests of one-line error texts.
#include "core/error.h"

#include <functional>
#include <string>

namespace relief::test {

inline std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace relief::test
