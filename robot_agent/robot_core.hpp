#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "robot_agent/battery_model.hpp"
#include "robot_agent/door_sensing.hpp"
#include "robot_agent/measurement_outbox.hpp"
#include "robot_agent/motion.hpp"
#include "robot_agent/navigation_timer.hpp"
#include "robot_agent/task.hpp"

namespace roomwise::agent {

/// Everything a robot is, immutable for its run.
struct RobotConfig {
    std::string robot_id = "robot-1";
    MotionLimits motion;
    BatteryModel battery;
    DoorSensingConfig sensing;
    NavigationTimerConfig timer;
    /// A door counts as passed when the route comes this close to its sensing point.
    double door_pass_radius_m = 0.75;
    /// Longest simulated sub-step, so sensing and door checks do not skip at high clock speed.
    domain::Seconds max_substep{0.1};
    std::chrono::milliseconds measurement_resend_after{3000};
    /// Door sensing points known from the building, for the door rule before any broadcast.
    std::map<int, domain::Point2> door_points;
};

/// A charging task has reached its station: the adapter calls ChargingStations.Charge.
struct ChargeCall {
    int station_id = 0;
    double battery_pct = 0;
    double charge_to_pct = 100;
};

/// One waypoint of the route the robot drives, with what happens on reaching it.
struct RoutePoint {
    domain::Point2 point;
    int goal_index = -1;   ///< reaching it completes this goal
    int door_check = 0;    ///< reaching it means entering this door's room: door must be open
};

/// Build the route of `task` from `start`: the planned path cut at each goal in order (the goal
/// appended where the path does not reach it), and a door check where the route passes the door
/// of a goal's room (or, without a path, a detour via that door's point). Gather tasks never
/// check doors: the robot measures them from outside.
[[nodiscard]] std::vector<RoutePoint> build_route(const TaskAssignment& task, domain::Pose2 start,
                                                  const std::map<int, domain::Point2>& door_points,
                                                  double door_pass_radius_m);

/// The pure robot (thesis 4.3.2): motion, battery (eq. 3.1), door sensing with an outbox, and
/// the execution of one task at a time with the navigation timer. No gRPC, no clock: the
/// adapter feeds in messages and time through step().
class RobotCore {
public:
    RobotCore(RobotConfig config, domain::Pose2 start, double battery_pct, uint64_t first_measurement_id);

    // --- inputs ---
    /// The latest door broadcast (replaces the previous one).
    void set_doors(std::vector<DoorReading> doors);
    /// The broadcast is gone (simulator unreachable): no door states known.
    void clear_doors();
    /// Start executing `task` at `now`. Fails if a task is already running or it has no goal.
    absl::Status assign(TaskAssignment task, domain::Timestamp now);
    /// Stop the current task if it is one of `task_ids`; it fails with "canceled".
    bool cancel(const std::vector<int64_t>& task_ids, const std::string& reason);
    /// Forget the current task without a result (the server no longer lists it).
    void drop_task();
    /// Charging progress from the station, percent.
    void charging_progress(double battery_pct);
    /// The station's stream ended: ok, or failed with `error`.
    void charging_finished(bool ok, const std::string& error);
    /// Block motion (an obstacle), for tests of the stuck detection.
    void set_blocked(bool blocked) { blocked_ = blocked; }
    /// Advance simulated time by `dt`, ending at `now`.
    void step(domain::Seconds dt, domain::Timestamp now);

    // --- outputs ---
    /// The finished task's result, once.
    [[nodiscard]] std::optional<TaskOutcome> take_outcome();
    /// The station to call, once, when a charging task arrives.
    [[nodiscard]] std::optional<ChargeCall> take_charge_call();
    MeasurementOutbox& outbox() { return outbox_; }

    [[nodiscard]] const domain::Pose2& pose() const { return follower_.pose(); }
    [[nodiscard]] double battery_pct() const { return battery_pct_; }
    [[nodiscard]] bool busy() const { return task_.has_value(); }
    [[nodiscard]] bool charging() const { return phase_ == Phase::kCharging; }
    [[nodiscard]] int64_t current_task_id() const;
    [[nodiscard]] std::vector<int64_t> held_task_ids() const;
    [[nodiscard]] const std::optional<TaskAssignment>& task() const { return task_; }
    [[nodiscard]] const RobotConfig& config() const { return config_; }

private:
    enum class Phase { kIdle, kMoving, kCharging };

    void substep(domain::Seconds dt, domain::Timestamp now);
    void on_waypoint_reached(std::size_t index, domain::Timestamp now);
    void finish(bool succeeded, std::string description);
    void sense(domain::Timestamp now);
    void add_odometry(const MotionStep& moved, double drain_pct);

    RobotConfig config_;
    TrajectoryFollower follower_;
    double battery_pct_;
    DoorSensing sensing_;
    MeasurementOutbox outbox_;
    std::map<int, DoorReading> doors_;
    std::uint64_t doors_generation_ = 0;  ///< bumped whenever doors_ changes (DoorSensing)
    bool blocked_ = false;

    Phase phase_ = Phase::kIdle;
    std::optional<TaskAssignment> task_;
    std::vector<RoutePoint> route_;
    std::size_t route_done_ = 0;  ///< route points already handled
    int goals_reached_ = 0;
    double progress_ = 0.0;
    std::optional<NavigationTimer> timer_;
    std::optional<ChargeCall> charge_call_;
    std::optional<TaskOutcome> outcome_;
    Odometry trip_;                   ///< driving since the current task was assigned
    std::vector<Odometry> at_goal_;   ///< trip_ when each goal was reached
};

}  // namespace roomwise::agent
