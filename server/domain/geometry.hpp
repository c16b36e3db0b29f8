#pragma once

#include <cmath>
#include <numbers>
#include <vector>

namespace roomwise::domain {

/// A point in the building's map frame, metres.
struct Point2 {
    double x_m = 0.0;
    double y_m = 0.0;

    friend bool operator==(const Point2&, const Point2&) = default;
};

/// A planar pose: position in metres and heading (yaw) in radians, map frame.
struct Pose2 {
    double x_m = 0.0;
    double y_m = 0.0;
    double yaw_rad = 0.0;

    [[nodiscard]] Point2 position() const { return {x_m, y_m}; }
};

/// A planar rotation as a unit quaternion about z (x = y = 0).
struct PlanarQuaternion {
    double z = 0.0;
    double w = 1.0;

    [[nodiscard]] static PlanarQuaternion from_yaw(double yaw_rad) {
        return {std::sin(yaw_rad / 2.0), std::cos(yaw_rad / 2.0)};
    }
    [[nodiscard]] double yaw_rad() const { return 2.0 * std::atan2(z, w); }
};

/// One waypoint of a trajectory: a position and the heading the robot holds on the segment
/// that arrives at it (thesis eq. 3.1 reads the orientation quaternion of each waypoint).
struct Waypoint {
    Point2 position;
    PlanarQuaternion orientation;
};

using Trajectory = std::vector<Waypoint>;

[[nodiscard]] inline double distance_m(Point2 a, Point2 b) {
    return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

[[nodiscard]] inline bool is_finite(Point2 p) {
    return std::isfinite(p.x_m) && std::isfinite(p.y_m);
}

/// `a` wrapped to (-pi, pi], radians (headings and turns of the agent's motion and battery model).
[[nodiscard]] inline double normalize_angle_rad(double a) {
    a = std::remainder(a, 2.0 * std::numbers::pi);
    return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace roomwise::domain
