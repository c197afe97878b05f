// SPDX-License-Identifier: MIT
#include "app/commands.h"

int main(int argc, char** argv) {
    return relief::app::run_main(relief::app::all_commands(), std::vector<std::string>(argv + 1, argv + argc));
}
