#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "domain/building.hpp"
#include "domain/geometry.hpp"
#include "domain/time.hpp"

namespace roomwise::domain {

using TaskId = std::int64_t;
using TargetId = std::int64_t;
using RobotId = std::string;

/// Thesis table 3.1. Priority is fixed per type except for execute tasks (2..4, user-chosen).
enum class TaskType { kGatherEnvironmentInfo = 1, kExecute = 2, kCharging = 3 };

/// Thesis table 3.2 uses Running, RanToCompletion, Cancel and Error; Pending is a task in the
/// queue that no robot holds.
enum class TaskStatus { kPending = 1, kRunning = 2, kRanToCompletion = 3, kCanceled = 4, kError = 5 };

inline constexpr int kGatherPriority = 1;
inline constexpr int kChargingPriority = 5;
inline constexpr int kMinExecutePriority = 2;
inline constexpr int kMaxExecutePriority = 4;

[[nodiscard]] constexpr bool is_final(TaskStatus s) {
    return s == TaskStatus::kRanToCompletion || s == TaskStatus::kCanceled ||
           s == TaskStatus::kError;
}

std::string_view to_string(TaskType t);
std::string_view to_string(TaskStatus s);
std::optional<TaskType> task_type_from_string(std::string_view s);
std::optional<TaskStatus> task_status_from_string(std::string_view s);

/// What robots reported driving for a task, summed over its attempts (docs/evaluation.md).
struct TaskOdometry {
    double distance_m = 0.0;
    double energy_pct = 0.0;  ///< percent of a full battery (thesis eq. 3.1, true weights)
    double drive_s = 0.0;     ///< simulated seconds moving or turning
};

/// A row of the tasks table (thesis table 3.2 plus attempts and timestamps).
struct Task {
    TaskId id = 0;
    TaskType type = TaskType::kExecute;
    TaskStatus status = TaskStatus::kPending;
    int priority = kMinExecutePriority;
    /// A custom point (execute), a door (gather) or a station (charging).
    TargetId target_id = 0;
    Point2 target;                      ///< resolved coordinates of the target
    std::optional<RoomId> target_room;  ///< nullopt: corridor
    std::optional<RobotId> robot_id;
    std::optional<TaskId> dependency;  ///< prerequisite execute task, thesis "dependency"
    std::string description;
    int attempts = 0;
    std::string last_error;
    Timestamp created_at{};
    std::optional<Timestamp> earliest_start;
    std::optional<Timestamp> start_time;   ///< when the robot received it
    std::optional<Timestamp> finish_time;  ///< when the result arrived
    std::int64_t attempt_token = 0;        ///< changes at every hand-out; stale results are rejected
    std::optional<TaskOdometry> odometry;  ///< nullopt until an attempt reported odometry
    /// Execute tasks: finish by then if at all possible (the expected-cost policy tries a task
    /// at risk of missing it even at a low success probability); nullopt: no deadline.
    std::optional<Timestamp> deadline;
};

/// Whether `t` missed its deadline as of `now`: it has one, and it finished (completed,
/// canceled or failed) after it, or is still unfinished when it has passed. A task finished by
/// its deadline, or without one, never misses; once missed, a task stays missed, so a count of
/// misses only grows (the /metrics counter, docs/api.md).
[[nodiscard]] bool missed_deadline(const Task& t, Timestamp now);

}  // namespace roomwise::domain
