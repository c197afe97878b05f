// SPDX-License-Identifier: MIT
// THE list of techniques. A new technique: add its folder renderer/techniques/<id>/ (info + factory),
// shaders/techniques/<id>/, one declaration below and one row in the table.
#include "renderer/techniques/registry.h"

#include "core/error.h"
#include "renderer/technique_scene.h"

namespace relief::renderer {

// Each declared in renderer/techniques/<id>/<id>.cpp.
#define RELIEF_TECHNIQUE(name)              \
    TechniqueInfo name##_info();            \
    std::unique_ptr<Technique> make_##name();
RELIEF_TECHNIQUE(flat)
RELIEF_TECHNIQUE(phong)
RELIEF_TECHNIQUE(bump)
RELIEF_TECHNIQUE(sgbump)
RELIEF_TECHNIQUE(normal)
RELIEF_TECHNIQUE(objnormal)
RELIEF_TECHNIQUE(parallax)
RELIEF_TECHNIQUE(steep)
RELIEF_TECHNIQUE(pom)
RELIEF_TECHNIQUE(relief)
RELIEF_TECHNIQUE(cone)
RELIEF_TECHNIQUE(rcone)
RELIEF_TECHNIQUE(vs)
RELIEF_TECHNIQUE(gs)
RELIEF_TECHNIQUE(tess)
RELIEF_TECHNIQUE(truth)
#undef RELIEF_TECHNIQUE

std::vector<TechniqueEntry> technique_registry() {
    return {
        {flat_info, make_flat},
        {phong_info, make_phong},
        {bump_info, make_bump},
        {sgbump_info, make_sgbump},
        {normal_info, make_normal},
        {objnormal_info, make_objnormal},
        {parallax_info, make_parallax},
        {steep_info, make_steep},
        {pom_info, make_pom},
        {relief_info, make_relief},
        {cone_info, make_cone},
        {rcone_info, make_rcone},
        {vs_info, make_vs},
        {gs_info, make_gs},
        {tess_info, make_tess},
        {truth_info, make_truth},
    };
}

std::vector<TechniqueInfo> all_technique_infos() {
    std::vector<TechniqueInfo> infos;
    for (const TechniqueEntry& e : technique_registry()) infos.push_back(e.info());
    return infos;
}

std::vector<std::string> technique_ids() {
    std::vector<std::string> ids;
    for (const TechniqueEntry& e : technique_registry()) ids.push_back(e.info().id);
    return ids;
}

namespace {
std::string valid_ids() {
    std::string s;
    for (const std::string& id : technique_ids()) s += (s.empty() ? "" : ", ") + id;
    return s;
}
}  // namespace

TechniqueInfo technique_info(const std::string& id) {
    for (const TechniqueEntry& e : technique_registry()) {
        TechniqueInfo info = e.info();
        if (info.id == id) return info;
    }
    throw Error("unknown technique '" + id + "' (valid: " + valid_ids() + ")");
}

std::unique_ptr<Technique> make_technique(const std::string& id) {
    for (const TechniqueEntry& e : technique_registry())
        if (e.info().id == id) return e.make();
    throw Error("unknown technique '" + id + "' (valid: " + valid_ids() + ")");
}

std::vector<std::string> parse_technique_list(const std::string& list) {
    if (list == "all") return technique_ids();
    std::vector<std::string> ids;
    size_t start = 0;
    while (start <= list.size()) {
        const size_t comma = std::min(list.find(',', start), list.size());
        const std::string id = list.substr(start, comma - start);
        if (id.empty()) throw Error("--techniques: empty name in '" + list + "' (valid: " + valid_ids() + ")");
        try {
            technique_info(id);
        } catch (const Error& e) {
            throw Error(std::string("--techniques: ") + e.what());
        }
        ids.push_back(id);
        start = comma + 1;
    }
    return ids;
}

std::map<std::string, ParamValues> default_param_values() {
    std::map<std::string, ParamValues> values;
    for (const TechniqueInfo& info : all_technique_infos()) values.emplace(info.id, ParamValues(info));
    values.emplace("scene", ParamValues(scene_param_info()));
    return values;
}

std::vector<ProgramDesc> technique_programs() {
    std::vector<ProgramDesc> all;
    for (const TechniqueEntry& e : technique_registry()) {
        const std::vector<ProgramDesc> p = e.make()->programs();
        all.insert(all.end(), p.begin(), p.end());
    }
    return all;
}

}  // namespace relief::renderer
