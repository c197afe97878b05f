// SPDX-License-Identifier: MIT
#include "app/commands.h"

namespace relief::app {

std::vector<CommandSpec> all_commands() {
    // clang-format off: one command per line (merge-friendly)
    return {
        view_command(),
        render_command(),
        compare_command(),
        gen_command(),
        bake_command(),
        mesh_command(),
        bench_command(),
        info_command(),
    };
    // clang-format on
}

}  // namespace relief::app
