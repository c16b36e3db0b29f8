#include "robot_agent/motion.hpp"
#include "domain/geometry.hpp"

#include <cmath>

namespace roomwise::agent {
namespace {

constexpr double kArrivedM = 1e-6;
constexpr double kAlignedRad = 1e-9;

}  // namespace

void TrajectoryFollower::set_route(std::vector<domain::Point2> waypoints) {
    route_ = std::move(waypoints);
    next_ = 0;
}

void TrajectoryFollower::stop() {
    route_.clear();
    next_ = 0;
}

MotionStep TrajectoryFollower::step(domain::Seconds dt) {
    MotionStep moved;
    double budget_s = dt.count();
    while (budget_s > 0.0 && next_ < route_.size()) {
        const auto target = route_[next_];
        const double dist = domain::distance_m(pose_.position(), target);
        if (dist <= kArrivedM) {
            pose_.x_m = target.x_m;
            pose_.y_m = target.y_m;
            ++next_;
            moved.reached_waypoint = true;
            break;
        }
        const double heading = std::atan2(target.y_m - pose_.y_m, target.x_m - pose_.x_m);
        const double turn = domain::normalize_angle_rad(heading - pose_.yaw_rad);
        if (std::fabs(turn) > kAlignedRad) {
            const double can_turn = limits_.turn_rate_radps * budget_s;
            if (can_turn >= std::fabs(turn)) {
                pose_.yaw_rad = heading;
                budget_s -= std::fabs(turn) / limits_.turn_rate_radps;
                moved.rotation_rad += std::fabs(turn);
            } else {
                pose_.yaw_rad = domain::normalize_angle_rad(pose_.yaw_rad + std::copysign(can_turn, turn));
                moved.rotation_rad += can_turn;
                budget_s = 0.0;
            }
            continue;
        }
        const double can_drive = limits_.speed_mps * budget_s;
        if (can_drive >= dist) {
            pose_.x_m = target.x_m;
            pose_.y_m = target.y_m;
            budget_s -= dist / limits_.speed_mps;
            moved.distance_m += dist;
            ++next_;
            moved.reached_waypoint = true;
            break;
        } else {
            pose_.x_m += can_drive * std::cos(heading);
            pose_.y_m += can_drive * std::sin(heading);
            moved.distance_m += can_drive;
            budget_s = 0.0;
        }
    }
    moved.used = dt - domain::Seconds{budget_s};
    return moved;
}

domain::Seconds TrajectoryFollower::duration_of(MotionLimits limits, domain::Pose2 start,
                                                const std::vector<domain::Point2>& waypoints,
                                                MotionStep* totals) {
    MotionStep sum;
    domain::Pose2 p = start;
    for (const auto& w : waypoints) {
        const double dist = domain::distance_m(p.position(), w);
        if (dist <= kArrivedM) continue;
        const double heading = std::atan2(w.y_m - p.y_m, w.x_m - p.x_m);
        sum.rotation_rad += std::fabs(domain::normalize_angle_rad(heading - p.yaw_rad));
        sum.distance_m += dist;
        p = {w.x_m, w.y_m, heading};
    }
    if (totals != nullptr) *totals = sum;
    return domain::Seconds{sum.distance_m / limits.speed_mps +
                           sum.rotation_rad / limits.turn_rate_radps};
}

}  // namespace roomwise::agent
