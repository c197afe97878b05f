// SPDX-License-Identifier: MIT
#include "core/atomic_file.h"

#include "core/error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace relief {

void write_file_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw file_error(path, "directory '" + dir.string() + "' does not exist");
    if (access(dir.c_str(), W_OK) != 0) throw file_error(path, "directory '" + dir.string() + "' is not writable");
    if (fs::is_directory(target, ec)) throw file_error(path, "is a directory");
    // The temporary name is unique per process so parallel writers of different files cannot collide.
    std::string temp_name = ".";
    temp_name.append(target.filename().string()).append(".tmp").append(std::to_string(getpid()));
    const fs::path temp = dir / temp_name;
    try {
        write(temp.string());
    } catch (...) {
        fs::remove(temp, ec);
        throw;
    }
    fs::rename(temp, target, ec);
    if (ec) {
        fs::remove(temp, ec);
        throw file_error(path, "cannot rename temporary file into place: " + ec.message());
    }
}

void write_bytes_atomically(const std::string& path, std::span<const std::uint8_t> bytes) {
    write_file_atomically(path, [&](const std::string& temp) {
        std::FILE* f = std::fopen(temp.c_str(), "wb");
        if (!f) throw file_error(path, std::string("cannot open for writing: ") + std::strerror(errno));
        const size_t written = std::fwrite(bytes.data(), 1, bytes.size(), f);
        const bool ok = written == bytes.size() && std::fflush(f) == 0;
        std::fclose(f);
        if (!ok) throw file_error(path, "write failed (disk full?)");
    });
}

std::string read_text_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw file_error(path, "cannot open for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw file_error(path, "read failed");
    return ss.str();
}

}  // namespace relief
