// SPDX-License-Identifier: MIT
#include "app/commands.h"
#include "core/huge_pages.h"

int main(int argc, char** argv) {
    relief::restart_with_huge_page_malloc(argv);  // big maps and BVHs: 20x cheaper page faults (core/huge_pages.h)
    return relief::app::run_main(relief::app::all_commands(), std::vector<std::string>(argv + 1, argv + argc));
}
