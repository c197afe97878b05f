// SPDX-License-Identifier: MIT
#include "core/huge_pages.h"

#include <cstdlib>
#include <fstream>
#include <string>

#if defined(__linux__)
#include <dlfcn.h>
#include <unistd.h>
#endif

namespace relief {

namespace {
/// The kernel's transparent huge page mode: "always", "madvise", "never" or "" (unknown).
std::string kernel_thp_mode() {
    std::ifstream mode_file("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    std::getline(mode_file, line);
    for (const char* mode : {"always", "madvise", "never"})
        if (line.find(std::string("[") + mode + "]") != std::string::npos) return mode;
    return "";
}
}  // namespace

void restart_with_huge_page_malloc(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    const std::string current = tunables ? tunables : "";
    if (current.find("glibc.malloc.hugetlb") != std::string::npos || std::getenv("RELIEF_NO_HUGE_PAGES")) return;
    if (kernel_thp_mode() != "madvise") return;  // "always": already huge; "never" or unknown: none to have
    // RenderDoc injected (LD_PRELOAD by renderdoccmd / qrenderdoc) takes itself out of LD_PRELOAD as it loads: the
    // exec would run without it, and the viewer's F11 and --capture could not hook the GL context.
    if (void* renderdoc = dlopen("librenderdoc.so", RTLD_NOW | RTLD_NOLOAD)) {
        dlclose(renderdoc);
        return;
    }
    std::string updated = current;
    if (!updated.empty()) updated += ':';
    updated += "glibc.malloc.hugetlb=1";
    if (setenv("GLIBC_TUNABLES", updated.c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);
    // Only reached if the exec failed: carry on as we are, without leaving the tunable for children.
    if (tunables) setenv("GLIBC_TUNABLES", current.c_str(), 1);
    else unsetenv("GLIBC_TUNABLES");
#else
    (void)argv;
#endif
}

std::string huge_page_malloc_status() {
    const std::string mode = kernel_thp_mode();
    if (mode == "always") return "on (kernel transparent_hugepage = always)";
    if (mode != "madvise") {
        std::string line = "off (kernel transparent_hugepage = ";
        line += mode.empty() ? "unknown" : mode.c_str();
        line += ')';
        return line;
    }
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && std::string(tunables).find("glibc.malloc.hugetlb=1") != std::string::npos)
        return "on (glibc.malloc.hugetlb=1, kernel transparent_hugepage = madvise)";
    return "off (glibc.malloc.hugetlb is not 1; kernel transparent_hugepage = madvise)";
}

}  // namespace relief
