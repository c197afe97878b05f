// SPDX-License-Identifier: MIT
// The parameter layer: every declared parameter accepts its whole range and refuses values outside it;
// unknown techniques and keys are errors that list what is valid.
#include "core/error.h"
#include "renderer/technique_scene.h"
#include "renderer/techniques/registry.h"

#include "tests/support/error_text.h"

#include <gtest/gtest.h>

#include <set>

using namespace relief;
using namespace relief::renderer;

namespace {
using test::error_of;
}  // namespace

TEST(TechniqueRegistry, IdsAreUniqueAndEveryInfoIsComplete) {
    std::set<std::string> ids;
    for (const TechniqueInfo& info : all_technique_infos()) {
        EXPECT_TRUE(ids.insert(info.id).second) << "duplicate id " << info.id;
        EXPECT_FALSE(info.display_name.empty()) << info.id;
        EXPECT_FALSE(info.short_name.empty()) << info.id;
        EXPECT_LE(info.short_name.size(), 12u) << info.id;
        EXPECT_GE(info.explanation.size(), 120u) << info.id << ": the explanation is 3-6 sentences";
        EXPECT_FALSE(make_technique(info.id)->programs().empty()) << info.id;
        for (const ParamSpec& p : info.params) {
            EXPECT_NO_THROW(check_value(p, p.default_value)) << info.id << "." << p.key << ": the default is in range";
            EXPECT_FALSE(p.help.empty()) << info.id << "." << p.key;
            if (p.type == ParamType::Choice) {
                EXPECT_GE(p.choices.size(), 2u) << info.id << "." << p.key;
            }
        }
    }
    EXPECT_TRUE(ids.count("flat") && ids.count("phong"));
}

TEST(TechniqueParams, EveryDeclaredRangeIsAcceptedAndTheOutsideRefused) {
    std::vector<TechniqueInfo> infos = all_technique_infos();
    infos.push_back(scene_param_info());
    for (const TechniqueInfo& info : infos) {
        for (const ParamSpec& p : info.params) {
            ParamValues v(info);
            const std::string name = info.id + "." + p.key;
            EXPECT_NO_THROW(v.set(p.key, p.lowest())) << name;
            EXPECT_NO_THROW(v.set(p.key, p.highest())) << name;
            EXPECT_EQ(v.get(p.key), p.highest()) << name;
            EXPECT_THROW(v.set(p.key, p.highest() + 1.0), Error) << name;
            EXPECT_THROW(v.set(p.key, p.lowest() - 1.0), Error) << name;
            if (p.type == ParamType::Int) {
                if (p.max > p.min) {
                    EXPECT_THROW(v.set(p.key, p.min + 0.5), Error) << name << ": ints are whole";
                }
                EXPECT_NO_THROW(v.set_text(p.key, std::to_string(int(p.max)))) << name;
            }
            if (p.type == ParamType::Choice) {
                for (const std::string& c : p.choices) {
                    v.set_text(p.key, c);
                    EXPECT_EQ(v.get_choice(p.key), c) << name;
                }
            }
            if (p.type == ParamType::Bool) {
                v.set_text(p.key, "on");
                EXPECT_TRUE(v.get_bool(p.key));
                v.set_text(p.key, "false");
                EXPECT_FALSE(v.get_bool(p.key));
            }
        }
    }
}

TEST(TechniqueParams, SetArgumentsParseAndErrorsNameTheValidChoices) {
    std::map<std::string, ParamValues> values = default_param_values();
    apply_set_arguments({"scene.height_bits=8", "scene.height_scale=0.1"}, values);
    EXPECT_EQ(values.at("scene").get_choice("height_bits"), "8");
    EXPECT_FLOAT_EQ(values.at("scene").get_float("height_scale"), 0.1f);

    const std::string unknown_id = error_of([&] { apply_set_arguments({"nope.steps=3"}, values); });
    EXPECT_NE(unknown_id.find("unknown technique 'nope'"), std::string::npos) << unknown_id;
    EXPECT_NE(unknown_id.find("phong"), std::string::npos) << unknown_id;

    const std::string unknown_key = error_of([&] { apply_set_arguments({"scene.bogus=3"}, values); });
    EXPECT_NE(unknown_key.find("unknown parameter 'bogus'"), std::string::npos) << unknown_key;
    EXPECT_NE(unknown_key.find("height_scale (float 0..0.25)"), std::string::npos) << unknown_key;

    const std::string range = error_of([&] { apply_set_arguments({"scene.height_scale=9"}, values); });
    EXPECT_EQ(range, "--set scene.height_scale: must be a number in 0..0.25, not '9'");
    EXPECT_EQ(error_of([&] { apply_set_arguments({"scene.height_bits=12"}, values); }),
              "--set scene.height_bits: must be 8, 16, 24 or 32, not '12'");
    EXPECT_EQ(error_of([&] { apply_set_arguments({"scene.map_size=abc"}, values); }),
              "--set scene.map_size: must be a whole number in 64..2048, not 'abc'");
    EXPECT_NE(error_of([&] { apply_set_arguments({"noequals"}, values); }).find("expected id.key=value"), std::string::npos);
    // Each error is one line.
    EXPECT_EQ(range.find('\n'), std::string::npos);
}

TEST(TechniqueRegistry, TechniqueListsParseAndUnknownNamesListTheValidOnes) {
    EXPECT_EQ(parse_technique_list("flat,phong"), (std::vector<std::string>{"flat", "phong"}));
    EXPECT_EQ(parse_technique_list("all"), technique_ids());
    const std::string e = error_of([] { parse_technique_list("flat,warp"); });
    EXPECT_NE(e.find("--techniques: unknown technique 'warp' (valid: flat, phong"), std::string::npos) << e;
    EXPECT_THROW(parse_technique_list("flat,,phong"), Error);
}
