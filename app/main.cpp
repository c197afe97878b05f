// SPDX-License-Identifier: MIT
#include "app/commands.h"
#include "app/relief_version.h"  // generated at configure time (cmake/ReliefVersion.cmake)
#include "core/huge_pages.h"

#include <cstring>
#include <iostream>

int main(int argc, char** argv) {
    if (argc == 2 && (std::strcmp(argv[1], "--version") == 0)) {
        std::cout << "relief " << RELIEF_VERSION << " (git " << RELIEF_GIT_REVISION << ")\n";
        return 0;
    }
    relief::restart_with_huge_page_malloc(argv);  // big maps and BVHs: 20x cheaper page faults (core/huge_pages.h)
    return relief::app::run_main(relief::app::all_commands(), std::vector<std::string>(argv + 1, argv + argc));
}
