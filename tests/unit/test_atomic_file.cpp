// SPDX-License-Identifier: MIT
#include "core/atomic_file.h"
#include "core/error.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

using namespace relief;
namespace fs = std::filesystem;

TEST(AtomicFile, WritesAndLeavesNoTemporary) {
    const std::string dir = test::output_dir("atomic_ok");
    const std::vector<std::uint8_t> bytes = {1, 2, 3};
    write_bytes_atomically(dir + "/x.bin", bytes);
    EXPECT_EQ(read_text_file(dir + "/x.bin"), std::string("\x01\x02\x03"));
    for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "x.bin");
}

TEST(AtomicFile, FailingWriterLeavesNothingBehind) {
    const std::string dir = test::output_dir("atomic_fail");
    for (const auto& e : fs::directory_iterator(dir)) fs::remove(e.path());
    EXPECT_THROW(write_file_atomically(dir + "/y.bin",
                                       [](const std::string& tmp) {
                                           write_bytes_atomically(tmp, std::vector<std::uint8_t>{9});
                                           throw Error("encoder failed");
                                       }),
                 Error);
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(AtomicFile, MissingDirectoryIsAClearError) {
    try {
        write_bytes_atomically("/nonexistent-dir/z.png", std::vector<std::uint8_t>{1});
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "/nonexistent-dir/z.png: directory '/nonexistent-dir' does not exist");
    }
}
