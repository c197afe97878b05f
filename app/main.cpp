// SPDX-License-Identifier: MIT
#include "app/commands.h"
#include "core/huge_pages.h"
#include "mesh/isolated_load.h"

#include <string_view>

int main(int argc, char** argv) {
    relief::restart_with_huge_page_malloc(argv);  // big maps and BVHs: 20x cheaper page faults (core/huge_pages.h)
    // The viewer loads untrusted models in a child: relief itself, started with this argument (mesh/isolated_load.h).
    if (argc >= 2 && std::string_view(argv[1]) == relief::mesh::kMeshLoaderArgument)
        return relief::mesh::run_mesh_loader_child(std::vector<std::string>(argv + 2, argv + argc));
    return relief::app::run_main(relief::app::all_commands(), std::vector<std::string>(argv + 1, argv + argc));
}
