#pragma once

#include <cmath>
#include <numbers>

namespace roomwise::common {

/// A point in the building's map frame, metres.
struct Point {
    double x_m = 0.0;
    double y_m = 0.0;
    friend bool operator==(const Point&, const Point&) = default;
};

/// A planar pose: position in metres, heading in radians, map frame.
struct Pose {
    double x_m = 0.0;
    double y_m = 0.0;
    double yaw_rad = 0.0;
    [[nodiscard]] Point position() const { return {x_m, y_m}; }
};

[[nodiscard]] inline double distance_m(Point a, Point b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

/// `a` wrapped to (-pi, pi].
[[nodiscard]] inline double normalize_angle_rad(double a) {
    a = std::remainder(a, 2.0 * std::numbers::pi);
    return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

/// Yaw of a planar unit quaternion (rotation about z).
[[nodiscard]] inline double yaw_from_quaternion_rad(double qz, double qw) { return 2.0 * std::atan2(qz, qw); }

/// Distance from `p` to the segment a-b, metres.
[[nodiscard]] inline double distance_to_segment_m(Point p, Point a, Point b) {
    const double dx = b.x_m - a.x_m;
    const double dy = b.y_m - a.y_m;
    const double len2 = dx * dx + dy * dy;
    if (len2 <= 0.0) return distance_m(p, a);
    double t = ((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len2;
    t = std::fmax(0.0, std::fmin(1.0, t));
    return distance_m(p, {a.x_m + t * dx, a.y_m + t * dy});
}

}  // namespace roomwise::common
