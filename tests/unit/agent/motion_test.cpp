#include <gtest/gtest.h>

#include <numbers>

#include "robot_agent/battery_model.hpp"
#include "robot_agent/motion.hpp"

namespace roomwise::agent {
namespace {

using domain::Seconds;
constexpr double kPi = std::numbers::pi;

TEST(TrajectoryFollower, DrivesThenTurnsAtItsSpeedAndTurnRate) {
    // 2 m east (4 s at 0.5 m/s), a quarter turn (pi/2 s at 1 rad/s), 2 m north (4 s).
    TrajectoryFollower f({0.5, 1.0}, {0, 0, 0});
    f.set_route({{2, 0}, {2, 2}});
    double distance = 0;
    double rotation = 0;
    auto run = [&](double seconds) {
        for (int i = 0; i < static_cast<int>(seconds * 100 + 0.5); ++i) {
            // Waypoints end a step early: keep stepping the rest of the 10 ms.
            Seconds left{0.01};
            while (left.count() > 1e-12 && !f.done()) {
                const auto m = f.step(left);
                distance += m.distance_m;
                rotation += m.rotation_rad;
                left -= m.used;
            }
        }
    };
    run(2.0);
    EXPECT_NEAR(f.pose().x_m, 1.0, 1e-9);
    EXPECT_NEAR(f.pose().y_m, 0.0, 1e-9);
    run(2.0);
    EXPECT_NEAR(f.pose().x_m, 2.0, 1e-6);
    EXPECT_NEAR(f.pose().yaw_rad, 0.0, 0.011) << "the turn starts only at the waypoint";
    run(kPi / 4);  // half way through the turn
    EXPECT_NEAR(f.pose().yaw_rad, kPi / 4, 0.011);
    EXPECT_NEAR(f.pose().y_m, 0.0, 1e-9);
    run(kPi / 4 + 4.0 + 0.02);
    EXPECT_TRUE(f.done());
    EXPECT_NEAR(f.pose().x_m, 2.0, 1e-9);
    EXPECT_NEAR(f.pose().y_m, 2.0, 1e-9);
    EXPECT_NEAR(distance, 4.0, 1e-9);
    EXPECT_NEAR(rotation, kPi / 2, 1e-9);
}

TEST(TrajectoryFollower, DurationOfMatchesHandComputation) {
    domain::Pose2 start{0, 0, kPi};  // facing west: a half turn first
    MotionStep totals;
    const auto d = TrajectoryFollower::duration_of({0.5, 1.0}, start, {{3, 0}, {3, 4}}, &totals);
    EXPECT_NEAR(totals.distance_m, 7.0, 1e-9);
    EXPECT_NEAR(totals.rotation_rad, kPi + kPi / 2, 1e-9);
    EXPECT_NEAR(d.count(), 7.0 / 0.5 + 1.5 * kPi / 1.0, 1e-9);
}

TEST(TrajectoryFollower, OneBigStepReachesOnlyTheNextWaypoint) {
    TrajectoryFollower f({1.0, 1.0}, {0, 0, 0});
    f.set_route({{1, 0}, {2, 0}});
    const auto m = f.step(Seconds{10.0});
    EXPECT_TRUE(m.reached_waypoint);
    EXPECT_NEAR(m.used.count(), 1.0, 1e-9);
    EXPECT_EQ(f.next_index(), 1U);
}

TEST(BatteryModel, Equation31HandComputed) {
    BatteryModel b{0.05, 0.02};
    // (0,0,0) -> (3,4,0): 5 m, no turn; -> (3,4,pi/2): a quarter turn in place; -> (3,6,pi/2): 2 m.
    const double drain = b.trajectory_drain_pct({{0, 0, 0}, {3, 4, 0}, {3, 4, kPi / 2}, {3, 6, kPi / 2}});
    EXPECT_NEAR(drain, 0.05 * 7.0 + 0.02 * kPi / 2, 1e-12);
    EXPECT_NEAR(b.drain_pct(10.0, kPi), 0.5 + 0.02 * kPi, 1e-12);
}

}  // namespace
}  // namespace roomwise::agent
