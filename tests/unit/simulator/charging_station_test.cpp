#include <gtest/gtest.h>

#include "simulator/charging_station.hpp"

namespace roomwise::sim {
namespace {

using domain::Seconds;

TEST(ChargingStation, FreeChargingFinishedFree) {
    ChargingStation st(3, {1.0});  // 1 % per second
    EXPECT_EQ(st.state(), StationState::kFree);
    ASSERT_TRUE(st.start("robot-1", 40.0, 90.0).ok());
    EXPECT_EQ(st.state(), StationState::kCharging);
    EXPECT_EQ(st.snapshot().robot_id, "robot-1");
    EXPECT_DOUBLE_EQ(st.snapshot().remaining_s, 50.0);

    // The scheduled charging event raises the battery and lowers the remaining time.
    EXPECT_FALSE(st.step(Seconds{10}));
    EXPECT_DOUBLE_EQ(st.snapshot().battery_pct, 50.0);
    EXPECT_DOUBLE_EQ(st.snapshot().remaining_s, 40.0);

    EXPECT_TRUE(st.step(Seconds{45})) << "reaches the target inside the step";
    EXPECT_EQ(st.state(), StationState::kChargingFinished);
    EXPECT_DOUBLE_EQ(st.snapshot().battery_pct, 90.0) << "never beyond the target";
    EXPECT_DOUBLE_EQ(st.snapshot().remaining_s, 0.0);
    EXPECT_FALSE(st.step(Seconds{10})) << "finished: no more events";

    EXPECT_FALSE(st.leave("robot-2").ok()) << "only the robot on it leaves";
    ASSERT_TRUE(st.leave("robot-1").ok());
    EXPECT_EQ(st.state(), StationState::kFree);
    EXPECT_TRUE(st.snapshot().robot_id.empty());
}

TEST(ChargingStation, BusyStationRefusesASecondRobot) {
    ChargingStation st(1, {});
    ASSERT_TRUE(st.start("robot-1", 10.0, 100.0).ok());
    const auto s = st.start("robot-2", 10.0, 100.0);
    EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
    EXPECT_NE(s.message().find("robot-1"), absl::string_view::npos) << s.message();
}

TEST(ChargingStation, DefaultRateChargesFullyInThirtyMinutes) {
    ChargingStation st(1, {});
    ASSERT_TRUE(st.start("r", 0.0, 100.0).ok());
    EXPECT_NEAR(st.snapshot().remaining_s, 1800.0, 1e-9);
    EXPECT_FALSE(st.step(Seconds{1799}));
    EXPECT_TRUE(st.step(Seconds{1}));
}

TEST(ChargingStation, AlreadyChargedRobotFinishesAtOnce) {
    ChargingStation st(1, {});
    ASSERT_TRUE(st.start("r", 95.0, 90.0).ok());
    EXPECT_EQ(st.state(), StationState::kChargingFinished);
}

TEST(ChargingStation, RejectsNonsenseLevels) {
    ChargingStation st(1, {});
    EXPECT_EQ(st.start("r", 120.0, 90.0).code(), absl::StatusCode::kInvalidArgument);
    EXPECT_EQ(st.state(), StationState::kFree);
    EXPECT_FALSE(st.leave("r").ok()) << "already free";
}

}  // namespace
}  // namespace roomwise::sim
