#pragma once

#include <cstddef>
#include <vector>

#include "domain/geometry.hpp"
#include "domain/time.hpp"

namespace roomwise::agent {

/// The robot's speed limits.
struct MotionLimits {
    double speed_mps = 0.5;
    double turn_rate_radps = 1.0;
};

/// How far one step moved the robot.
struct MotionStep {
    double distance_m = 0.0;
    double rotation_rad = 0.0;  ///< absolute
    domain::Seconds used{0.0};  ///< of the step's duration
    bool reached_waypoint = false;
};

/// Follows a polyline of waypoints: at each waypoint it turns in place to face the next one at
/// the turn rate, then drives straight at the speed (a differential-drive robot without
/// acceleration limits). Advanced only by step().
class TrajectoryFollower {
public:
    TrajectoryFollower(MotionLimits limits, domain::Pose2 start) : limits_(limits), pose_(start) {}

    /// Replace the waypoints to visit, in order, starting from the current pose.
    void set_route(std::vector<domain::Point2> waypoints);
    /// Drop the route; the robot stands still.
    void stop();
    /// Advance by up to `dt` of simulated time. The step ends early when it reaches a waypoint
    /// (reached_waypoint, next_index() moved on) so the caller can act there, or when the route
    /// is finished.
    MotionStep step(domain::Seconds dt);

    [[nodiscard]] bool done() const { return next_ >= route_.size(); }
    /// Index of the waypoint being approached (== route size when done).
    [[nodiscard]] std::size_t next_index() const { return next_; }
    [[nodiscard]] const domain::Pose2& pose() const { return pose_; }
    [[nodiscard]] const MotionLimits& limits() const { return limits_; }

    /// Time to follow `waypoints` from `start` at `limits`, and the distance and rotation.
    [[nodiscard]] static domain::Seconds duration_of(MotionLimits limits, domain::Pose2 start,
                                                     const std::vector<domain::Point2>& waypoints,
                                                     MotionStep* totals = nullptr);

private:
    MotionLimits limits_;
    domain::Pose2 pose_;
    std::vector<domain::Point2> route_;
    std::size_t next_ = 0;
};

}  // namespace roomwise::agent
