// SPDX-License-Identifier: MIT
#pragma once
// Input files: what a loader checks before it opens one.
#include <string>

namespace relief {

/// Checks that an input path names a regular file that can be opened for reading (symlinks followed).
/// A FIFO, character or block device, socket or directory is refused: reading one can block forever or
/// never end. Throws relief::Error "path: problem" (one line). Every image and mesh loader calls it first.
void check_input_file(const std::string& path);

}  // namespace relief
