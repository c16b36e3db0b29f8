#include "robot_agent/odometry.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "robot_agent/robot_core.hpp"
#include "robot_core_fixtures.hpp"

namespace roomwise::agent {
namespace {

using domain::Seconds;
using domain::Timestamp;
constexpr double kPi = std::numbers::pi;
using testing::config;
using testing::execute;
using testing::kT0;
using testing::run;

TEST(SplitByTask, LegsBetweenGoalsTheRestToTheFailedTaskZeroAfter) {
    const Odometry trip{10, 1, 0.6, 25};
    const auto out = split_by_task(trip, {{3, 0, 0.15, 6}}, 3);
    ASSERT_EQ(out.size(), 3U);
    EXPECT_DOUBLE_EQ(out[0].distance_m, 3);
    EXPECT_DOUBLE_EQ(out[1].distance_m, 7) << "the failed task gets the rest of the trip";
    EXPECT_DOUBLE_EQ(out[1].energy_pct, 0.45);
    EXPECT_DOUBLE_EQ(out[1].drive_s, 19);
    EXPECT_DOUBLE_EQ(out[2].distance_m, 0) << "never attempted";
}

TEST(SplitByTask, DrivingAfterTheLastGoalCountsToTheLastTask) {
    const auto out = split_by_task({5, 0, 0.25, 10}, {{4, 0, 0.2, 8}}, 1);
    ASSERT_EQ(out.size(), 1U);
    EXPECT_DOUBLE_EQ(out[0].distance_m, 5);
    EXPECT_TRUE(split_by_task({1, 0, 0, 1}, {}, 0).empty());
}

TEST(RobotCoreOdometry, LargeTaskReportsEachLegByEquation31) {
    RobotCore core(config(), {0, 0, 0}, 100.0, 1);
    Timestamp now = kT0;
    // Facing east: 2 m; turn pi/2, 2 m; turn pi/2, 2 m.
    ASSERT_TRUE(core.assign(execute({{1, {2, 0}, {}, 0}, {2, {2, 2}, {}, 0}, {3, {0, 2}, {}, 0}}), now).ok());
    auto o = run(core, now, 40.0);
    ASSERT_TRUE(o.has_value());
    ASSERT_TRUE(o->succeeded);
    ASSERT_EQ(o->task_odometry.size(), 3U);
    EXPECT_NEAR(o->task_odometry[0].distance_m, 2.0, 1e-9);
    EXPECT_NEAR(o->task_odometry[0].rotation_rad, 0.0, 1e-9);
    EXPECT_NEAR(o->task_odometry[0].energy_pct, 0.05 * 2, 1e-9);
    EXPECT_NEAR(o->task_odometry[0].drive_s, 4.0, 1e-6);
    for (int i = 1; i < 3; ++i) {
        EXPECT_NEAR(o->task_odometry[i].distance_m, 2.0, 1e-9);
        EXPECT_NEAR(o->task_odometry[i].rotation_rad, kPi / 2, 1e-9);
        EXPECT_NEAR(o->task_odometry[i].energy_pct, 0.05 * 2 + 0.02 * kPi / 2, 1e-9);
        EXPECT_NEAR(o->task_odometry[i].drive_s, 4.0 + kPi / 2, 1e-6);
    }
    double energy = 0;
    for (const auto& leg : o->task_odometry) energy += leg.energy_pct;
    EXPECT_NEAR(energy, 100.0 - core.battery_pct(), 1e-9) << "the battery the robot lost";
}

TEST(RobotCoreOdometry, AFailedAttemptReportsTheDrivingUpToTheClosedDoor) {
    RobotCore core(config(), {0, 1, 0}, 100.0, 1);
    Timestamp now = kT0;
    core.set_doors({{5, {5, 1}, false, now}});
    ASSERT_TRUE(core.assign(execute({{1, {5, -2}, {}, 5}}, {{0, 1}, {3, 1}, {5, 1}, {5, -2}}), now).ok());
    auto o = run(core, now, 60.0);
    ASSERT_TRUE(o.has_value());
    EXPECT_EQ(o->description, "door closed");
    ASSERT_EQ(o->task_odometry.size(), 1U);
    EXPECT_NEAR(o->task_odometry[0].distance_m, 5.0, 1e-9);
    EXPECT_NEAR(o->task_odometry[0].energy_pct, 0.25, 1e-9);
}

TEST(RobotCoreOdometry, ANewTaskStartsFromZero) {
    RobotCore core(config(), {0, 0, 0}, 100.0, 1);
    Timestamp now = kT0;
    ASSERT_TRUE(core.assign(execute({{1, {3, 0}, {}, 0}}), now).ok());
    ASSERT_TRUE(run(core, now, 20.0).has_value());
    ASSERT_TRUE(core.assign(execute({{2, {4, 0}, {}, 0}}), now).ok());
    auto o = run(core, now, 20.0);
    ASSERT_TRUE(o.has_value());
    EXPECT_NEAR(o->task_odometry.at(0).distance_m, 1.0, 1e-9);
}

}  // namespace
}  // namespace roomwise::agent
