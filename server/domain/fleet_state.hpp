#pragma once

#include <optional>
#include <vector>

#include "domain/building.hpp"
#include "domain/geometry.hpp"
#include "domain/task.hpp"
#include "domain/time.hpp"

namespace roomwise::domain {

/// A robot's task request (thesis table 4.2).
struct TaskRequest {
    RobotId robot_id;
    double battery_pct = 100.0;  ///< 0..100
    Pose2 pose;
};

/// A door as the doors table holds it.
struct DoorState {
    Door door;
    std::optional<bool> open;                ///< last measured status; nullopt: never measured
    std::optional<Timestamp> last_update;    ///< last measurement time
    bool is_used = false;                    ///< a robot is heading there on a gather task
};

/// Charging station states (thesis Figure 4.8).
enum class StationStatus { kFree = 1, kCharging = 2, kChargingFinished = 3, kReserved = 4 };

std::string_view to_string(StationStatus s);
std::optional<StationStatus> station_status_from_string(std::string_view s);

/// A charging station as the charging_stations table holds it.
struct StationState {
    ChargingStation station;
    StationStatus status = StationStatus::kFree;
    std::optional<RobotId> robot_id;
    double battery_level_pct = 0.0;  ///< of the robot on it
    Seconds remaining{0.0};          ///< until the station is free
};

/// Everything the allocator decides on, loaded in one go from the repository.
struct AllocationSnapshot {
    std::vector<Task> pending_execute;  ///< Pending execute tasks (and their pending prerequisites)
    std::vector<TaskId> unfinished_ids; ///< ids of execute tasks not yet RanToCompletion (any status)
    std::vector<DoorState> doors;
    std::vector<StationState> stations;
};

}  // namespace roomwise::domain
