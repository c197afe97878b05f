// SPDX-License-Identifier: MIT
#pragma once
// The one cancellation type: a long job (a map operation, a bake, a viewer background job) that notices it was
// asked to stop throws relief::Cancelled and leaves nothing behind. Not a relief::Error: cancelling is not a
// failure, so `catch (const Error&)` does not swallow it.
#include <stdexcept>

namespace relief {

class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace relief
