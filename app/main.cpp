// SPDX-License-Identifier: MIT
#include "app/commands.h"
#include "app/relief_version.h"  // generated at configure time (cmake/ReliefVersion.cmake)
#include "core/huge_pages.h"
#include "mesh/isolated_load.h"

#include <string_view>

#include <cstring>
#include <iostream>

int main(int argc, char** argv) {
    if (argc == 2 && (std::strcmp(argv[1], "--version") == 0)) {
        std::cout << "relief " << RELIEF_VERSION << " (git " << RELIEF_GIT_REVISION << ")\n";
        return 0;
    }
    relief::restart_with_huge_page_malloc(argv);  // big maps and BVHs: 20x cheaper page faults (core/huge_pages.h)
    // The viewer loads untrusted models in a child: relief itself, started with this argument (mesh/isolated_load.h).
    if (argc >= 2 && std::string_view(argv[1]) == relief::mesh::kMeshLoaderArgument)
        return relief::mesh::run_mesh_loader_child(std::vector<std::string>(argv + 2, argv + argc));
    return relief::app::run_main(relief::app::all_commands(), std::vector<std::string>(argv + 1, argv + argc));
}
