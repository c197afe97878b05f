// SPDX-License-Identifier: MIT
#include "app/cli.h"
#include "app/commands.h"

#include <gtest/gtest.h>

using namespace relief::app;

namespace {
CommandSpec toy() {
    CommandSpec c;
    c.name = "toy";
    c.synopsis = "relief toy";
    c.flags = {{"size", "WxH", "size"}, {"n", "N", "count"}, {"set", "K=V", "override", true}, {"fast", "", "switch"}};
    c.max_positionals = 1;
    c.run = [](const ParsedArgs&) { return 0; };
    return c;
}
}  // namespace

TEST(Cli, ParsesFlagsBothWaysAndRepeats) {
    const ParsedArgs a = parse_args(toy(), {"--size=64x32", "--n", "5", "--set", "a=1", "--set=b=2", "--fast", "pos"});
    EXPECT_EQ(a.get_size("size", {0, 0}, 1, 100), std::make_pair(64, 32));
    EXPECT_EQ(a.get_int("n", 0, 0, 10), 5);
    EXPECT_EQ(a.get_all("set"), (std::vector<std::string>{"a=1", "b=2"}));
    EXPECT_TRUE(a.has("fast"));
    EXPECT_EQ(a.positionals(), std::vector<std::string>{"pos"});
}

TEST(Cli, BadFlagsAreUsageErrorsNamingTheFlag) {
    EXPECT_THROW(parse_args(toy(), {"--bogus"}), UsageError);
    EXPECT_THROW(parse_args(toy(), {"--n"}), UsageError);
    EXPECT_THROW(parse_args(toy(), {"--fast=1"}), UsageError);
    EXPECT_THROW(parse_args(toy(), {"a", "b"}), UsageError);
    EXPECT_THROW(parse_args(toy(), {"--n", "1", "--n", "2"}), UsageError);
    try {
        parse_args(toy(), {"--n", "11"}).get_int("n", 0, 0, 10);
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "--n: 11 is out of range [0, 10]");
    }
}

TEST(Cli, UnknownCommandAndFlagExitTwo) {
    const std::vector<CommandSpec> cmds = {toy()};
    testing::internal::CaptureStderr();
    EXPECT_EQ(run_main(cmds, {"nope"}), 2);
    EXPECT_EQ(run_main(cmds, {"toy", "--bogus"}), 2);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("unknown command 'nope'"), std::string::npos);
    EXPECT_NE(err.find("unknown flag --bogus for 'toy'"), std::string::npos);
    // One error line and a one-line hint, not the whole help.
    EXPECT_EQ(err, "relief: unknown command 'nope'\nsee relief --help\n"
                   "relief toy: unknown flag --bogus for 'toy'\nsee relief toy --help\n");
}

TEST(Cli, LibraryErrorsAboutArgumentsAreUsageErrors) {
    CommandSpec c = toy();
    c.run = [](const ParsedArgs&) -> int { return as_usage([]() -> int { throw relief::Error("blur: r: -3 is out of range"); }); };
    testing::internal::CaptureStderr();
    EXPECT_EQ(run_main({c}, {"toy"}), 2);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "relief toy: blur: r: -3 is out of range\nsee relief toy --help\n");
    c.run = [](const ParsedArgs&) -> int { throw relief::Error("a.png: file not found\n(second line)"); };
    testing::internal::CaptureStderr();
    EXPECT_EQ(run_main({c}, {"toy"}), 1);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "relief toy: a.png: file not found; (second line)\n");
    c.run = [](const ParsedArgs&) -> int { std::vector<int> v; v.resize(v.max_size() + 1); return 0; };
    testing::internal::CaptureStderr();
    EXPECT_EQ(run_main({c}, {"toy"}), 1);
    EXPECT_NE(testing::internal::GetCapturedStderr().find("relief toy: a size is too large"), std::string::npos);
}

TEST(Cli, EveryRealCommandHasHelp) {
    for (const CommandSpec& c : all_commands()) {
        testing::internal::CaptureStdout();
        EXPECT_EQ(run_main(all_commands(), {c.name, "--help"}), 0) << c.name;
        const std::string out = testing::internal::GetCapturedStdout();
        EXPECT_NE(out.find("usage: relief " + c.name), std::string::npos) << c.name;
    }
}
