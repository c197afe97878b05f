// SPDX-License-Identifier: MIT
#pragma once
// Large allocations backed by transparent huge pages. On the 2-core VM Relief is built on, touching fresh
// 4 KiB pages costs ~11 us each (2.7 ms per MB: a 1M-triangle BVH build spends most of its time in page
// faults); with 2 MiB pages it is 0.13 ms per MB (docs/BENCHMARKS.md, "Baking"). Linux hands out huge
// pages only to memory marked with madvise (transparent_hugepage = madvise, the common default), and glibc
// marks its heap that way only when the process starts with GLIBC_TUNABLES=glibc.malloc.hugetlb=1: a
// tunable cannot be set from inside a running process. So a program's main() calls this first.
#include <string>

namespace relief {

/// If glibc's malloc does not use transparent huge pages yet and the kernel offers them (madvise mode),
/// re-executes this program (/proc/self/exe, same argv) with glibc.malloc.hugetlb=1 added to
/// GLIBC_TUNABLES. Returns without doing anything when the tunable is already set (so it runs at most
/// once), when the kernel's mode is "always" (nothing to gain) or "never", when RELIEF_NO_HUGE_PAGES is
/// set, when RenderDoc is loaded (the exec would drop it), off Linux, or when the exec fails (the program
/// then simply runs with 4 KiB pages).
void restart_with_huge_page_malloc(char** argv);

/// One line for `relief info`: "on (...)" when this process's malloc uses transparent huge pages (the
/// tunable is set and the kernel mode is madvise or always), else "off (why)".
std::string huge_page_malloc_status();

}  // namespace relief
