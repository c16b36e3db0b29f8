#include "planner/battery_model.hpp"

#include <algorithm>
#include <cmath>

namespace roomwise::planner {

double path_length_m(const domain::Trajectory& t) {
    double len = 0.0;
    for (std::size_t i = 1; i < t.size(); ++i) len += domain::distance_m(t[i - 1].position, t[i].position);
    return len;
}

double rotation_rad(const domain::Trajectory& t) {
    double rot = 0.0;
    for (std::size_t i = 1; i < t.size(); ++i) {
        const auto& a = t[i - 1].orientation;
        const auto& b = t[i].orientation;
        // w of conj(a) * b for rotations about z.
        const double w = std::clamp(std::abs(a.w * b.w + a.z * b.z), 0.0, 1.0);
        rot += 2.0 * std::acos(w);
    }
    return rot;
}

double consumption_pct(const domain::Trajectory& t, BatteryWeights w) {
    return w.position_pct_per_m * path_length_m(t) + w.angle_pct_per_rad * rotation_rad(t);
}

domain::Trajectory make_trajectory(std::span<const domain::Point2> points,
                                   std::optional<double> start_yaw_rad) {
    domain::Trajectory out;
    if (points.empty()) return out;
    out.reserve(points.size());
    std::optional<double> yaw = start_yaw_rad;
    if (!yaw) {
        for (std::size_t i = 1; i < points.size(); ++i) {
            if (domain::distance_m(points[i - 1], points[i]) > 1e-9) {
                yaw = std::atan2(points[i].y_m - points[i - 1].y_m, points[i].x_m - points[i - 1].x_m);
                break;
            }
        }
    }
    double heading = yaw.value_or(0.0);
    out.push_back({points[0], domain::PlanarQuaternion::from_yaw(heading)});
    for (std::size_t i = 1; i < points.size(); ++i) {
        if (domain::distance_m(points[i - 1], points[i]) > 1e-9) {
            heading = std::atan2(points[i].y_m - points[i - 1].y_m, points[i].x_m - points[i - 1].x_m);
        }
        out.push_back({points[i], domain::PlanarQuaternion::from_yaw(heading)});
    }
    return out;
}

}  // namespace roomwise::planner
