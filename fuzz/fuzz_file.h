// SPDX-License-Identifier: MIT
#pragma once
// Relief's loaders take paths (the format follows the extension), so each fuzz input is written to one
// temporary file per process, named with the extension under test, and loaded from there. RAM-backed
// /dev/shm when present keeps that cheap.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace relief::fuzz {

inline std::string temp_path(const char* extension) {
    const char* dir =
        access("/dev/shm", W_OK) == 0 ? "/dev/shm" : (std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp");
    return std::string(dir) + "/relief-fuzz-" + std::to_string(getpid()) + extension;
}

/// Writes `data` to `path`, replacing it; aborts when the file cannot be written (a setup problem, not a finding).
inline void write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
        std::perror(path.c_str());
        std::abort();
    }
}

}  // namespace relief::fuzz
