#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "domain/fleet_state.hpp"
#include "domain/task.hpp"

namespace roomwise::services {

/// A door measurement a robot forwarded (thesis table 4.4).
struct DoorObservation {
    domain::RobotId robot_id;
    domain::DoorId door_id = 0;
    domain::Timestamp measured_at{};
    bool open = false;
    std::uint64_t measurement_id = 0;  ///< robot-chosen; a resend is stored once
};

/// What robots report besides task requests: measurements and their own state. Implemented
/// over the database by the app (and by the open-possibility table it keeps in memory).
class FleetEvents {
public:
    virtual ~FleetEvents() = default;
    /// Stores the measurements and updates the open possibilities; returns how many were new.
    virtual absl::StatusOr<std::size_t> ingest(std::span<const DoorObservation> batch) = 0;
    /// Notes a connected robot's latest battery and pose; stored later, in a batch with the
    /// other robots' (FleetRecorder::flush_heartbeats), so a large fleet does not commit once
    /// per robot and second.
    virtual void robot_heartbeat(const domain::RobotId& robot, double battery_pct,
                                 domain::Pose2 pose) = 0;
    /// Records a robot's last known battery, pose and connection now (connects, disconnects).
    virtual absl::Status robot_seen(const domain::RobotId& robot, double battery_pct,
                                    domain::Pose2 pose, bool connected,
                                    std::optional<domain::TaskId> current_task) = 0;
};

}  // namespace roomwise::services
