// SPDX-License-Identifier: MIT
// libFuzzer target: `--set id.key=value` arguments (one per line) applied to every technique's and the
// scene's parameters, as relief render does, then described as labels do. relief::Error is the expected answer.
#include "core/error.h"
#include "renderer/techniques/registry.h"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::map<std::string, relief::renderer::ParamValues> defaults =
        relief::renderer::default_param_values();
    std::vector<std::string> arguments;
    std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
    for (std::string line; std::getline(lines, line);) arguments.push_back(line);
    std::map<std::string, relief::renderer::ParamValues> values = defaults;
    try {
        relief::renderer::apply_set_arguments(arguments, values);
        for (const auto& [id, v] : values) (void)v.to_string();
    } catch (const relief::Error&) {}
    return 0;
}
