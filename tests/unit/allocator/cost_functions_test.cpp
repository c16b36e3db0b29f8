#include "allocator/cost_functions.hpp"

#include <gtest/gtest.h>

namespace roomwise::allocator {
namespace {

TEST(ExecuteCost, TermsAreNonNegativePenalties) {
    const domain::ExecuteWeights w{1.0, 0.01, 10.0, 2.0, 20.0};
    CostInputs in;
    in.battery_pct = 6.0;
    in.goals = 3;
    in.waiting_s = 600.0;
    in.possibility = 0.25;
    in.priority = 3;
    const auto t = execute_cost(in, w, 1800.0);
    EXPECT_DOUBLE_EQ(t.battery, 2.0);              // 1 * 6 / 3
    EXPECT_DOUBLE_EQ(t.waiting, 0.01 * 1200.0);    // 1800 - 600 still missing
    EXPECT_DOUBLE_EQ(t.possibility, 10.0 * 0.75);  // 1 - 0.25
    EXPECT_DOUBLE_EQ(t.priority, 2.0);             // 4 - 3 levels below the top
    in.waiting_s = 7200.0;
    in.priority = 9;  // clamped to 4
    const auto u = execute_cost(in, w, 1800.0);
    EXPECT_DOUBLE_EQ(u.waiting, 0.0);
    EXPECT_DOUBLE_EQ(u.priority, 0.0);
}

TEST(DoorCost, StaleUncertainFreeDoorIsCheapest) {
    const domain::DoorWeights w{1.0, 0.001, 2.0, 1000.0};
    CostInputs in;
    in.battery_pct = 1.0;
    in.staleness_s = 3600.0;
    in.possibility = 0.5;
    const auto t = door_cost(in, w, 14400.0);
    EXPECT_DOUBLE_EQ(t.battery, 1.0);
    EXPECT_DOUBLE_EQ(t.time, 0.001 * 10800.0);
    EXPECT_DOUBLE_EQ(t.possibility, 0.0);
    EXPECT_DOUBLE_EQ(t.is_used, 0.0);
    in.possibility = 1.0;
    in.is_used = true;
    in.staleness_s = 1e9;  // capped
    const auto u = door_cost(in, w, 14400.0);
    EXPECT_DOUBLE_EQ(u.possibility, 2.0);
    EXPECT_DOUBLE_EQ(u.is_used, 1000.0);
    EXPECT_DOUBLE_EQ(u.time, 0.0);
}

TEST(StationCost, BatteryPlusRemainingTime) {
    CostInputs in;
    in.battery_pct = 2.0;
    in.remaining_s = 100.0;
    const auto t = station_cost(in, domain::StationWeights{1.0, 0.05});
    EXPECT_DOUBLE_EQ(t.sum(), 2.0 + 5.0);
}

}  // namespace
}  // namespace roomwise::allocator
