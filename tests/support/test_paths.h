// SPDX-License-Identifier: MIT
#pragma once
// Where tests find their data and put their output; paths come from the build, never the working directory.
#include <filesystem>
#include <string>

namespace relief::test {

inline std::string source_dir() { return RELIEF_SOURCE_DIR; }
inline std::string golden_dir() { return RELIEF_SOURCE_DIR "/tests/golden"; }
inline std::string data_dir() { return RELIEF_SOURCE_DIR "/tests/data"; }
/// build/test-output/<sub>, created on demand: actual and diff images of failed golden tests go here.
inline std::string output_dir(const std::string& sub = "") {
    const std::filesystem::path p = std::filesystem::path(RELIEF_TEST_OUTPUT_DIR) / sub;
    std::filesystem::create_directories(p);
    return p.string();
}

}  // namespace relief::test
