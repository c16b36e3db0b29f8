// FlagParser (CLI11 underneath): flags win over ROOMWISE_* variables, which win over defaults;
// unknown flags and stray arguments are errors that name them; bool flags take every form.
#include "common/flags.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace roomwise::common {
namespace {

absl::Status parse(FlagParser& p, std::vector<const char*> args) {
    args.insert(args.begin(), "prog");
    return p.parse(static_cast<int>(args.size()), args.data());
}

struct EnvVar {
    EnvVar(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
    ~EnvVar() { ::unsetenv(name_); }
    const char* name_;
};

TEST(FlagParser, FlagWinsOverEnvironmentWhichWinsOverDefault) {
    double range = 1.5;
    FlagParser p("prog");
    p.add("sensor-range", &range, "m");
    {
        FlagParser none("prog");
        double r = 1.5;
        none.add("sensor-range", &r, "m");
        ASSERT_TRUE(parse(none, {}).ok());
        EXPECT_DOUBLE_EQ(r, 1.5);
    }
    EnvVar env("ROOMWISE_SENSOR_RANGE", "2.5");
    {
        FlagParser from_env("prog");
        double r = 1.5;
        from_env.add("sensor-range", &r, "m");
        ASSERT_TRUE(parse(from_env, {}).ok());
        EXPECT_DOUBLE_EQ(r, 2.5);
    }
    ASSERT_TRUE(parse(p, {"--sensor-range", "3.5"}).ok());
    EXPECT_DOUBLE_EQ(range, 3.5);
}

TEST(FlagParser, ToolsIgnoreTheEnvironment) {
    EnvVar env("ROOMWISE_SERVER", "elsewhere:1");
    std::string server = "127.0.0.1:50051";
    FlagParser p("tool", FlagParser::Environment::kIgnore);
    p.add("server", &server, "address");
    ASSERT_TRUE(parse(p, {}).ok());
    EXPECT_EQ(server, "127.0.0.1:50051");
}

TEST(FlagParser, UnknownFlagIsAnErrorNamingIt) {
    std::string server;
    FlagParser p("prog");
    p.add("server", &server, "address");
    const auto s = parse(p, {"--server", "a:1", "--speed", "3"});
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find("unknown flag"), std::string::npos) << s;
    EXPECT_NE(s.message().find("--speed"), std::string::npos) << s;
}

TEST(FlagParser, StrayArgumentIsAnError) {
    std::string server;
    FlagParser p("prog");
    p.add("server", &server, "address");
    EXPECT_FALSE(parse(p, {"a:1"}).ok());
}

TEST(FlagParser, BadNumberNamesTheFlagAndValue) {
    int count = 1;
    FlagParser p("prog");
    p.add("count", &count, "robots");
    const auto s = parse(p, {"--count", "many"});
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find("--count"), std::string::npos) << s;
    EXPECT_NE(s.message().find("many"), std::string::npos) << s;
}

TEST(FlagParser, BoolTakesEveryForm) {
    for (const auto& [args, want] : std::vector<std::pair<std::vector<const char*>, bool>>{
             {{}, true},
             {{"--sense-doors"}, true},
             {{"--sense-doors=false"}, false},
             {{"--sense-doors", "false"}, false},
             {{"--sense-doors", "true"}, true}}) {
        bool sense = true;
        std::string other;
        FlagParser p("prog");
        p.add("sense-doors", &sense, "doors");
        p.add("other", &other, "x");
        ASSERT_TRUE(parse(p, args).ok());
        EXPECT_EQ(sense, want) << (args.empty() ? "" : args.back());
    }
}

TEST(FlagParser, OptionalIsSetOnlyWhenGiven) {
    std::optional<double> brier;
    FlagParser p("prog", FlagParser::Environment::kIgnore);
    p.add("assert-brier-max", &brier, "B");
    ASSERT_TRUE(parse(p, {}).ok());
    EXPECT_FALSE(brier.has_value());
    FlagParser q("prog", FlagParser::Environment::kIgnore);
    q.add("assert-brier-max", &brier, "B");
    ASSERT_TRUE(parse(q, {"--assert-brier-max=0.2"}).ok());
    EXPECT_DOUBLE_EQ(brier.value_or(0), 0.2);
}

TEST(FlagParser, HelpIsReportedAndUsageListsFlagsAndVariables) {
    std::string server;
    FlagParser p("prog");
    p.add("server", &server, "address");
    ASSERT_TRUE(parse(p, {"--help"}).ok());
    EXPECT_TRUE(p.help_requested());
    EXPECT_NE(p.usage().find("--server"), std::string::npos) << p.usage();
    EXPECT_NE(p.usage().find("ROOMWISE_SERVER"), std::string::npos) << p.usage();
    EXPECT_TRUE(p.has("server"));
    EXPECT_FALSE(p.has("speed"));
}

}  // namespace
}  // namespace roomwise::common
