// SPDX-License-Identifier: MIT
#include "renderer/technique.h"

#include "core/error.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace relief::renderer {

namespace {

std::string format_number(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}

std::string join_choices(const ParamSpec& p) {
    std::string s;
    for (const std::string& c : p.choices) s += (s.empty() ? "" : "|") + c;
    return s;
}

std::string describe_range(const ParamSpec& p) {
    switch (p.type) {
    case ParamType::Bool: return "bool";
    case ParamType::Choice: return "choice " + join_choices(p);
    case ParamType::Int: return "int " + format_number(p.min) + ".." + format_number(p.max);
    case ParamType::Float: return "float " + format_number(p.min) + ".." + format_number(p.max);
    }
    return "";
}

std::string value_text(const ParamSpec& p, double v) {
    switch (p.type) {
    case ParamType::Bool: return v != 0.0 ? "on" : "off";
    case ParamType::Choice: return p.choices.at(size_t(v));
    default: return format_number(v);
    }
}

}  // namespace

const ParamSpec* TechniqueInfo::find_param(const std::string& key) const {
    for (const ParamSpec& p : params)
        if (p.key == key) return &p;
    return nullptr;
}

std::string describe_params(const TechniqueInfo& info) {
    if (info.params.empty()) return "(no parameters)";
    std::string s;
    for (const ParamSpec& p : info.params)
        s += (s.empty() ? "" : ", ") + p.key + " (" + describe_range(p) + ", default " + value_text(p, p.default_value) + ")";
    return s;
}

ParamValues::ParamValues(const TechniqueInfo& info) : owner_id_(info.id), specs_(info.params) {
    for (const ParamSpec& p : specs_) values_[p.key] = p.default_value;
}

const ParamSpec& ParamValues::spec(const std::string& key) const {
    for (const ParamSpec& p : specs_)
        if (p.key == key) return p;
    std::string valid;
    for (const ParamSpec& p : specs_) valid += (valid.empty() ? "" : ", ") + p.key + " (" + describe_range(p) + ")";
    throw Error(owner_id_ + ": unknown parameter '" + key + "' (valid: " + (valid.empty() ? "none" : valid) + ")");
}

void ParamValues::set(const std::string& key, double value) {
    const ParamSpec& p = spec(key);
    const bool whole = p.type != ParamType::Float;
    if (!std::isfinite(value) || value < p.min || value > p.max || (whole && value != std::floor(value)))
        throw Error(owner_id_ + "." + key + ": " + format_number(value) + " is out of range (" + describe_range(p) + ")");
    values_[key] = value;
}

void ParamValues::set_text(const std::string& key, const std::string& text) {
    const ParamSpec& p = spec(key);
    const std::string where = owner_id_ + "." + key + ": ";
    if (p.type == ParamType::Bool) {
        if (text == "1" || text == "true" || text == "on" || text == "yes") return set(key, 1.0);
        if (text == "0" || text == "false" || text == "off" || text == "no") return set(key, 0.0);
        throw Error(where + "'" + text + "' is not a bool (use on/off, true/false or 1/0)");
    }
    if (p.type == ParamType::Choice) {
        for (size_t i = 0; i < p.choices.size(); ++i)
            if (p.choices[i] == text) return set(key, double(i));
        throw Error(where + "'" + text + "' is not one of " + join_choices(p));
    }
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size())
        throw Error(where + "'" + text + "' is not a number (" + describe_range(p) + ")");
    set(key, v);
}

double ParamValues::get(const std::string& key) const {
    spec(key);
    return values_.at(key);
}

const std::string& ParamValues::get_choice(const std::string& key) const {
    const ParamSpec& p = spec(key);
    return p.choices.at(size_t(values_.at(key)));
}

std::string ParamValues::to_string() const {
    std::string s;
    for (const ParamSpec& p : specs_) s += (s.empty() ? "" : " ") + p.key + "=" + value_text(p, values_.at(p.key));
    return s;
}

void ParamValues::apply_uniforms(GLuint program) const {
    for (const ParamSpec& p : specs_) {
        if (p.uniform.empty()) continue;
        const GLint loc = glGetUniformLocation(program, p.uniform.c_str());
        if (loc < 0) continue;
        const double v = values_.at(p.key);
        if (p.type == ParamType::Float) glProgramUniform1f(program, loc, float(v));
        else glProgramUniform1i(program, loc, int(v));
    }
}

void apply_set_arguments(const std::vector<std::string>& set_arguments, std::map<std::string, ParamValues>& values) {
    for (const std::string& arg : set_arguments) {
        const std::string where = "--set " + arg + ": ";
        const size_t dot = arg.find('.');
        const size_t eq = arg.find('=');
        if (dot == std::string::npos || eq == std::string::npos || dot > eq || dot == 0 || eq == dot + 1)
            throw Error(where + "expected id.key=value (e.g. pom.steps=32)");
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
            throw Error("--set " + std::string(e.what()));
        }
    }
}

}  // namespace relief::renderer
