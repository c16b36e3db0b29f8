#pragma once

#include <optional>
#include <span>

#include "domain/geometry.hpp"

namespace roomwise::planner {

/// Weights of thesis eq. 3.1, battery in percent.
struct BatteryWeights {
    double position_pct_per_m = 0.05;   ///< W_position: percent per metre driven
    double angle_pct_per_rad = 0.02;    ///< W_angle: percent per radian turned
};

/// Sum of the segment lengths, metres.
[[nodiscard]] double path_length_m(const domain::Trajectory& t);

/// Sum over waypoints i >= 1 of 2 * acos(|w|) of the rotation from waypoint i-1's orientation to
/// waypoint i's (the heading change at each waypoint), radians.
[[nodiscard]] double rotation_rad(const domain::Trajectory& t);

/// Thesis eq. 3.1: B = sum W_position * |segment| + W_angle * 2 acos(|w_rel|), percent.
[[nodiscard]] double consumption_pct(const domain::Trajectory& t, BatteryWeights w);

/// A trajectory through `points`: each waypoint's orientation is the heading of the segment that
/// arrives at it (a zero-length segment keeps the previous heading). The first waypoint carries
/// `start_yaw_rad` when given, else the first segment's heading, so the initial turn counts only
/// when the start heading is known.
[[nodiscard]] domain::Trajectory make_trajectory(std::span<const domain::Point2> points,
                                                 std::optional<double> start_yaw_rad = {});

}  // namespace roomwise::planner
