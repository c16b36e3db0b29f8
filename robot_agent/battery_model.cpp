#include "robot_agent/battery_model.hpp"
#include "domain/geometry.hpp"

#include <cmath>

namespace roomwise::agent {

double BatteryModel::trajectory_drain_pct(const std::vector<domain::Pose2>& waypoints) const {
    double total = 0.0;
    for (std::size_t i = 1; i < waypoints.size(); ++i) {
        const auto& a = waypoints[i - 1];
        const auto& b = waypoints[i];
        total += drain_pct(domain::distance_m(a.position(), b.position()),
                           std::fabs(domain::normalize_angle_rad(b.yaw_rad - a.yaw_rad)));
    }
    return total;
}

}  // namespace roomwise::agent
