// SPDX-License-Identifier: MIT
#pragma once
// Relief's command line: `relief <command> [flags]`. Each command declares its flags once; parsing, --help
// and usage errors come from the declarations. Unknown commands or flags print usage to stderr and exit 2.
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace relief::app {

/// Bad command line: printed with the command's usage, exit code 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct FlagSpec {
    std::string name;        ///< without the leading "--"
    std::string value_name;  ///< empty: a switch that takes no value
    std::string help;
    bool repeatable = false;
};

class ParsedArgs {
public:
    bool has(const std::string& flag) const { return values_.count(flag) != 0; }
    /// The flag's value, or `fallback` if absent.
    std::string get(const std::string& flag, const std::string& fallback = "") const;
    std::vector<std::string> get_all(const std::string& flag) const;
    /// Parses an integer flag within [lo, hi]; throws UsageError naming the flag otherwise.
    int get_int(const std::string& flag, int fallback, int lo, int hi) const;
    double get_double(const std::string& flag, double fallback, double lo, double hi) const;
    /// Parses "WxH" or "N" (square) within [lo, hi] per side.
    std::pair<int, int> get_size(const std::string& flag, std::pair<int, int> fallback, int lo, int hi) const;
    const std::vector<std::string>& positionals() const { return positionals_; }

private:
    friend ParsedArgs parse_args(const struct CommandSpec&, const std::vector<std::string>&);
    std::map<std::string, std::vector<std::string>> values_;
    std::vector<std::string> positionals_;
};

struct CommandSpec {
    std::string name;
    std::string summary;     ///< one line for `relief --help`
    std::string synopsis;    ///< e.g. "relief compare A.png B.png [flags]"
    std::string description; ///< a paragraph for `relief <command> --help`
    std::vector<FlagSpec> flags;
    int min_positionals = 0;
    int max_positionals = 0;
    std::function<int(const ParsedArgs&)> run;  ///< returns the exit code; throws relief::Error for failures
};

ParsedArgs parse_args(const CommandSpec& spec, const std::vector<std::string>& args);
std::string command_help(const CommandSpec& spec);

/// Runs `relief` with argv; the full program, testable in-process.
int run_main(const std::vector<CommandSpec>& commands, const std::vector<std::string>& args);

}  // namespace relief::app
