// SPDX-License-Identifier: MIT
#pragma once
// Writes files so that a reader never sees half of one: the bytes go to a temporary file in the same
// directory, which is renamed over the target only once it is complete.
#include <cstdint>
#include <functional>
#include <span>
#include <string>

namespace relief {

/// Calls write(temp_path) and renames temp_path to path when it returns; on any exception the temporary
/// file is removed and the exception propagates. Throws relief::Error naming `path` if the directory is
/// not writable or the rename fails.
void write_file_atomically(const std::string& path, const std::function<void(const std::string& temp_path)>& write);

/// Writes bytes to path atomically.
void write_bytes_atomically(const std::string& path, std::span<const std::uint8_t> bytes);

/// Reads a whole file; throws relief::Error naming the file if it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace relief
