#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/config.hpp"
#include "app/predictor_setup.hpp"

namespace roomwise::app {
namespace {

absl::StatusOr<Config> parse(std::vector<const char*> args) {
    args.insert(args.begin(), "roomwise-server");
    return parse_config(static_cast<int>(args.size()), args.data(), {});
}

TEST(ConfigPredictor, DefaultsToAutoAndToTheTableForTheOracle) {
    auto c = parse({});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(c->predictor, std::nullopt);
    EXPECT_EQ(effective_predictor(*c, false), "auto");
    // The oracle allocates with the truth through the table.
    EXPECT_EQ(effective_predictor(*c, true), "table");
    EXPECT_EQ(c->measurement_max_future_s, 300);
    EXPECT_EQ(c->expected_observation_hold_s, 300.0);
    // Asked for, a predictor is what it says, with the oracle too (which then refuses it).
    c = parse({"--predictor", "table"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(effective_predictor(*c, false), "table");
    c = parse({"--predictor", "pooled"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(effective_predictor(*c, true), "pooled");
}

TEST(ConfigPredictor, RebuildsFromEightWeeksOfHistoryUnlessAskedForAll) {
    const domain::Timestamp now = std::chrono::sys_days{std::chrono::year{2027} / 3 / 1};
    auto c = parse({});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(predictor_history_start(*c, now), now - std::chrono::days(56));
    c = parse({"--predictor-history-days", "0"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(predictor_history_start(*c, now), std::nullopt);
    auto bad = parse({"--predictor-history-days", "-3"});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.status().message().find("predictor-history-days"), std::string::npos);
}

TEST(ConfigPredictor, AcceptsTheModelsAndRefusesOthers) {
    for (const char* name : {"auto", "slot", "pooled", "periodic", "persistence", "table"}) {
        auto c = parse({"--predictor", name});
        ASSERT_TRUE(c.ok()) << name << ": " << c.status();
        EXPECT_EQ(c->predictor, name);
    }
    auto bad = parse({"--predictor", "fremen"});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.status().message().find("'predictor'"), std::string::npos) << bad.status();
    EXPECT_NE(bad.status().message().find("'fremen'"), std::string::npos) << bad.status();
}

TEST(ConfigDispatchPolicy, ThesisByDefaultExpectedOnRequest) {
    auto c = parse({});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(allocator_config(*c).policy, allocator::DispatchPolicy::kExpected);
    c = parse({"--dispatch-policy", "thesis"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(allocator_config(*c).policy, allocator::DispatchPolicy::kThesis);
    auto bad = parse({"--dispatch-policy", "greedy"});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.status().message().find("'greedy'"), std::string::npos) << bad.status();
}

TEST(ConfigFleetAssignment, OffByDefaultOnRequest) {
    auto c = parse({});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_FALSE(allocator_config(*c).expected.fleet.enabled);
    c = parse({"--fleet-assignment", "true"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_TRUE(allocator_config(*c).expected.fleet.enabled);
    EXPECT_TRUE(allocator::validate(allocator_config(*c)).ok());
    auto bad = parse({"--fleet-assignment", "yes"});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.status().message().find("'yes'"), std::string::npos) << bad.status();
}

TEST(ConfigPredictor, ExpectedPolicySettingsReachTheAllocator) {
    auto c = parse({});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(allocator_config(*c).expected.min_attempt_p, 0.1);
    EXPECT_DOUBLE_EQ(allocator_config(*c).expected.outlook.observation_hold_s, 300.0);
    EXPECT_DOUBLE_EQ(allocator_config(*c).expected.gather_release_value, 0.0);
    EXPECT_DOUBLE_EQ(allocator_config(*c).expected.idle_min_attempt_p, 0.02);
    EXPECT_TRUE(allocator_config(*c).expected.marginal_rank);
    c = parse({"--expected-marginal-rank", "false"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_FALSE(allocator_config(*c).expected.marginal_rank);
    c = parse({});
    ASSERT_TRUE(c.ok()) << c.status();
    c = parse({"--expected-idle-min-attempt-p", "0"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(allocator_config(*c).expected.idle_min_attempt_p, 0.0);
    EXPECT_FALSE(parse({"--expected-idle-min-attempt-p", "1.5"}).ok());
    {
        auto cfg = allocator_config(*c);
        cfg.expected.idle_min_attempt_p = -0.1;
        EXPECT_FALSE(allocator::validate(cfg).ok());
    }
    c = parse({"--expected-gather-release-value", "1000"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(allocator_config(*c).expected.gather_release_value, 1000.0);
    EXPECT_FALSE(parse({"--expected-gather-release-value", "-1"}).ok());
    c = parse({"--expected-min-attempt-p", "0", "--expected-observation-hold-s", "120"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_DOUBLE_EQ(allocator_config(*c).expected.min_attempt_p, 0.0);
    EXPECT_DOUBLE_EQ(allocator_config(*c).expected.outlook.observation_hold_s, 120.0);
    EXPECT_TRUE(allocator::validate(allocator_config(*c)).ok());
    auto bad = parse({"--expected-min-attempt-p", "1.5"});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.status().message().find("expected-min-attempt-p"), std::string::npos);
    EXPECT_FALSE(parse({"--expected-observation-hold-s", "-1"}).ok());
}

TEST(ConfigPredictor, MeasurementClockSettings) {
    auto c = parse(
        {"--measurement-max-future-s", "60", "--measurement-horizon", "2026-01-01T00:00:00Z"});
    ASSERT_TRUE(c.ok()) << c.status();
    EXPECT_EQ(c->measurement_max_future_s, 60);
    EXPECT_EQ(c->measurement_horizon,
              std::chrono::sys_days{std::chrono::year{2026} / std::chrono::January / 1});
    EXPECT_FALSE(parse({"--measurement-horizon", "yesterday"}).ok());
    EXPECT_FALSE(parse({"--measurement-max-future-s", "-1"}).ok());
}

TEST(PredictorSetup, GroupsDoorsByRoomKind) {
    domain::Building b;
    b.rooms.push_back({.id = 1, .name = "Office 1", .kind = "office"});
    b.doors.push_back({.id = 7, .room_id = 1, .init_open_possibility = 0.3});
    Config c;
    c.slot_minutes = 30;
    const auto pc = predictor_config_for(c, b);
    EXPECT_EQ(pc.pooled.door_group.at(7), "office");
    EXPECT_EQ(pc.slot.slot_length, std::chrono::minutes(30));
    EXPECT_DOUBLE_EQ(pc.prior_open, 0.3);
}

}  // namespace
}  // namespace roomwise::app
