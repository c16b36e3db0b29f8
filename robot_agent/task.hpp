#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "domain/geometry.hpp"
#include "domain/time.hpp"
#include "robot_agent/odometry.hpp"

namespace roomwise::agent {

/// Thesis table 3.1.
enum class TaskKind { kGather, kExecute, kCharging };

/// One goal of a task (thesis table 4.3).
struct TaskGoalPoint {
    int64_t task_id = 0;
    domain::Point2 point;
    std::optional<domain::Timestamp> expected_arrival;
    /// The door of the room the goal lies in; 0 for the corridor.
    int door_id = 0;
};

/// A task as the robot executes it: one goal (small task) or several in order (large task),
/// along the server's planned path.
struct TaskAssignment {
    std::vector<int64_t> task_ids;
    TaskKind kind = TaskKind::kExecute;
    std::vector<TaskGoalPoint> goals;
    std::vector<domain::Point2> path;  ///< may be empty: then straight lines (via doors)
    int64_t attempt_token = 0;
    int station_id = 0;        ///< charging tasks
    int door_id = 0;           ///< gather tasks
    double charge_to_pct = 100.0;
};

/// Thesis table 4.5.
struct TaskOutcome {
    std::vector<int64_t> task_ids;
    TaskKind kind = TaskKind::kExecute;
    bool succeeded = false;
    std::string description;
    int64_t attempt_token = 0;
    int goals_reached = 0;
    /// What the attempt cost, one entry per task id (split_by_task).
    std::vector<Odometry> task_odometry;
};

[[nodiscard]] inline const char* to_string(TaskKind k) {
    switch (k) {
        case TaskKind::kGather: return "gather";
        case TaskKind::kExecute: return "execute";
        case TaskKind::kCharging: return "charging";
    }
    return "?";
}

}  // namespace roomwise::agent
