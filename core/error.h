// SPDX-License-Identifier: MIT
#pragma once
// Relief's error policy (docs/ARCHITECTURE.md, "Errors"): bad files and bad arguments at a boundary throw
// relief::Error whose what() is one line naming the file or argument and the problem; the CLI prints it and
// exits non-zero. Our own logic errors are asserts.
#include <stdexcept>
#include <string>

namespace relief {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Error about one file: "path: problem".
inline Error file_error(const std::string& path, const std::string& problem) {
    return Error(path + ": " + problem);
}

}  // namespace relief
