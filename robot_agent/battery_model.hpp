#pragma once

#include <vector>

#include "domain/geometry.hpp"

namespace roomwise::agent {

/// Battery drain of thesis eq. 3.1 with the robot's own (true) weights:
/// W_position x distance + W_angle x rotation, in percent of a full battery.
struct BatteryModel {
    double w_position_pct_per_m = 0.05;
    double w_angle_pct_per_rad = 0.02;

    /// Drain of moving `distance_m` and turning `rotation_rad` (absolute), percent.
    [[nodiscard]] double drain_pct(double distance_m, double rotation_rad) const {
        return w_position_pct_per_m * distance_m + w_angle_pct_per_rad * rotation_rad;
    }

    /// Eq. 3.1 over a trajectory: per consecutive pair, W_position x |p_i - p_{i-1}| +
    /// W_angle x 2 arccos(w) of the relative rotation, which for a planar rotation is |yaw_i -
    /// yaw_{i-1}| wrapped to [0, pi].
    [[nodiscard]] double trajectory_drain_pct(const std::vector<domain::Pose2>& waypoints) const;
};

}  // namespace roomwise::agent
