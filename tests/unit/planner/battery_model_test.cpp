#include "planner/battery_model.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace roomwise::planner {
namespace {

using domain::Point2;
constexpr double kPi = std::numbers::pi;

TEST(BatteryModel, HandComputedEquation31) {
    // East 3 m, then north 4 m, starting while facing north: turn right 90 deg, drive 3,
    // turn left 90 deg, drive 4. B = 0.05 * 7 + 0.02 * (pi/2 + pi/2).
    const std::vector<Point2> pts{{0, 0}, {3, 0}, {3, 4}};
    const auto t = make_trajectory(pts, kPi / 2);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_NEAR(t[0].orientation.yaw_rad(), kPi / 2, 1e-12);
    EXPECT_NEAR(t[1].orientation.yaw_rad(), 0.0, 1e-12);
    EXPECT_NEAR(t[2].orientation.yaw_rad(), kPi / 2, 1e-12);
    EXPECT_DOUBLE_EQ(path_length_m(t), 7.0);
    EXPECT_NEAR(rotation_rad(t), kPi, 1e-12);
    EXPECT_NEAR(consumption_pct(t, {0.05, 0.02}), 0.35 + 0.02 * kPi, 1e-12);
}

TEST(BatteryModel, WithoutStartHeadingTheFirstTurnIsFree) {
    const std::vector<Point2> pts{{0, 0}, {3, 0}, {3, 4}};
    const auto t = make_trajectory(pts);
    EXPECT_NEAR(rotation_rad(t), kPi / 2, 1e-12);
}

TEST(BatteryModel, TurningBackIsPiNotMore) {
    // A U-turn: heading 0 then pi. 2 acos(|w|) of the relative rotation is pi.
    const std::vector<Point2> pts{{0, 0}, {1, 0}, {0, 0}};
    EXPECT_NEAR(rotation_rad(make_trajectory(pts)), kPi, 1e-9);
    // Turning from +170 deg to -170 deg is 20 deg, not 340.
    domain::Trajectory t{{{0, 0}, domain::PlanarQuaternion::from_yaw(170 * kPi / 180)},
                         {{1, 0}, domain::PlanarQuaternion::from_yaw(-170 * kPi / 180)}};
    EXPECT_NEAR(rotation_rad(t), 20 * kPi / 180, 1e-9);
}

TEST(BatteryModel, ZeroLengthSegmentKeepsHeading) {
    const std::vector<Point2> pts{{0, 0}, {0, 1}, {0, 1}};
    const auto t = make_trajectory(pts);
    EXPECT_NEAR(t[2].orientation.yaw_rad(), kPi / 2, 1e-12);
    EXPECT_NEAR(rotation_rad(t), 0.0, 1e-12);
}

}  // namespace
}  // namespace roomwise::planner
