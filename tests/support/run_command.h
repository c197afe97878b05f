// SPDX-License-Identifier: MIT
#pragma once
// Runs a shell command for CLI tests and captures its exit code, stdout and stderr separately.
#include "tests/support/test_paths.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace relief::test {

struct CommandResult {
    int exit_code = -1;
    std::string out, err;
};

inline std::string relief_binary() { return RELIEF_BINARY; }

/// Runs `command` with /bin/sh; stderr goes to a temporary file so the two streams stay apart.
inline CommandResult run_command(const std::string& command) {
    static int counter = 0;
    const std::string err_path = output_dir("cli") + "/stderr_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".txt";
    CommandResult r;
    FILE* p = ::popen((command + " 2>" + err_path).c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf{};
    size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    const int status = ::pclose(p);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(err_path);
    std::stringstream ss;
    ss << in.rdbuf();
    r.err = ss.str();
    std::remove(err_path.c_str());
    return r;
}

/// Counts lines (a trailing newline does not start a new one).
inline int line_count(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n + (!s.empty() && s.back() != '\n');
}

}  // namespace relief::test
