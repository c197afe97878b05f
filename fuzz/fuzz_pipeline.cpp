// SPDX-License-Identifier: MIT
// libFuzzer target: the `relief gen` pipeline text, one step per line ("name:key=value,..."), parsed and
// checked against the operation table as cmd_gen does before any work. Nothing is run (a valid
// "perlin:size=8192" would only measure the generator). relief::Error is the expected answer.
#include "core/error.h"
#include "maps/operations.h"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::vector<relief::maps::OperationSpec> ops = relief::maps::all_operations();
    std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
    std::string line;
    while (std::getline(lines, line)) {
        try {
            const relief::maps::PipelineStep step = relief::maps::parse_step(line);
            const relief::maps::OperationSpec* spec = relief::maps::find_operation(ops, step.operation);
            if (spec != nullptr) (void)relief::maps::resolve_params(*spec, step.params);
        } catch (const relief::Error&) {}
    }
    return 0;
}
