// SPDX-License-Identifier: MIT
#include "core/input_file.h"

#include "core/error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace relief {

void check_input_file(const std::string& path) {
    if (path.empty()) throw Error("an input path is empty");
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        const int err = errno;
        if (err == ENOENT) {
            struct stat lst {};
            if (::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) throw file_error(path, "is a broken symlink");
            throw file_error(path, "file not found");
        }
        throw file_error(path, std::string("cannot read: ") + std::strerror(err));
    }
    if (S_ISDIR(st.st_mode)) throw file_error(path, "is a directory, not a file");
    if (S_ISFIFO(st.st_mode)) throw file_error(path, "is not a regular file but a FIFO (named pipe)");
    if (S_ISCHR(st.st_mode)) throw file_error(path, "is not a regular file but a character device");
    if (S_ISBLK(st.st_mode)) throw file_error(path, "is not a regular file but a block device");
    if (S_ISSOCK(st.st_mode)) throw file_error(path, "is not a regular file but a socket");
    if (!S_ISREG(st.st_mode)) throw file_error(path, "is not a regular file");
    // O_NONBLOCK: should the file be swapped for a FIFO after the stat, the open still does not block.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw file_error(path, std::string("cannot open for reading: ") + std::strerror(errno));
    ::close(fd);
}

}  // namespace relief
