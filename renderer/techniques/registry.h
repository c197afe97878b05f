// SPDX-License-Identifier: MIT
#pragma once
// The explicit list of techniques (registry.cpp holds the one table; no static-initialisation tricks).
#include "renderer/technique.h"

#include <memory>
#include <string>
#include <vector>

namespace relief::renderer {

struct TechniqueEntry {
    TechniqueInfo (*info)();
    std::unique_ptr<Technique> (*make)();
};

/// Every technique, in display order (ground truth last).
std::vector<TechniqueEntry> technique_registry();
std::vector<TechniqueInfo> all_technique_infos();
std::vector<std::string> technique_ids();
/// The declaration for `id`; throws relief::Error "unknown technique 'x' (valid: ...)".
TechniqueInfo technique_info(const std::string& id);
/// A new, unbuilt technique (call build()); throws like technique_info.
std::unique_ptr<Technique> make_technique(const std::string& id);
/// Parses "flat,phong,pom" (or "all"); throws "--techniques: unknown technique 'x' (valid: ...)".
std::vector<std::string> parse_technique_list(const std::string& list);
/// Default values for every technique and for "scene", keyed by id (the input of apply_set_arguments).
std::map<std::string, ParamValues> default_param_values();
/// Every program of every technique, for the program catalog.
std::vector<ProgramDesc> technique_programs();

}  // namespace relief::renderer
