// SPDX-License-Identifier: MIT
#include "renderer/technique.h"

#include "core/error.h"

namespace relief::renderer {

void apply_set_arguments(const std::vector<std::string>& set_arguments, std::map<std::string, ParamValues>& values) {
    for (const std::string& arg : set_arguments) {
        const std::string where = "--set " + arg + ": ";
        const size_t dot = arg.find('.');
        const size_t eq = arg.find('=');
        if (dot == std::string::npos || eq == std::string::npos || dot > eq || dot == 0 || eq == dot + 1)
            throw Error(where + "expected id.key=value (e.g. pom.max_steps=32)");
        const std::string id = arg.substr(0, dot), key = arg.substr(dot + 1, eq - dot - 1), text = arg.substr(eq + 1);
        auto it = values.find(id);
        if (it == values.end()) {
            std::string valid;
            for (const auto& [k, v] : values) valid += (valid.empty() ? "" : ", ") + k;
            throw Error(where + "unknown technique '" + id + "' (valid here: " + valid + ")");
        }
        try {
            it->second.set_text(key, text);
        } catch (const Error& e) {
            throw Error("--set " + std::string(e.what()));  // e names "id.key"
        }
    }
}

}  // namespace relief::renderer
