#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "domain/fleet_state.hpp"
#include "domain/robot_factsheet.hpp"
#include "domain/task.hpp"
#include "services/measurement_admission.hpp"

namespace roomwise::services {

/// A door measurement a robot forwarded (thesis table 4.4).
struct DoorObservation {
    domain::RobotId robot_id;
    domain::DoorId door_id = 0;
    domain::Timestamp measured_at{};
    bool open = false;
    std::uint64_t measurement_id = 0;  ///< robot-chosen; a resend is stored once
};

/// A measurement of a batch that was not stored, and why.
struct RejectedObservation {
    std::uint64_t measurement_id = 0;
    MeasurementRejection reason = MeasurementRejection::kUnknownDoor;
    std::string message;
};

/// What ingest() did with a batch: every observation is either accepted (stored now, or a
/// resend of one stored before) or listed in `rejected`.
struct IngestOutcome {
    std::size_t stored = 0;  ///< new rows
    std::vector<RejectedObservation> rejected;
};

/// Readings of fixed door sensors are stored under the source "sensor:<name>"; import sources
/// may not start with it, so the two never share ids.
inline constexpr std::string_view kSensorSourcePrefix = "sensor:";

/// One reading of imported history (a door-contact or access-control log's line) or of a
/// fixed door sensor.
struct HistoryReading {
    std::string id;  ///< the source's own id (a line number, an event id): imported once
    domain::DoorId door_id = 0;
    domain::Timestamp measured_at{};
    bool open = false;
};

/// A reading of an import that was not stored, and why.
struct RejectedReading {
    std::string id;
    MeasurementRejection reason = MeasurementRejection::kUnknownDoor;
    std::string message;
};

/// What import_history() did: every reading is stored, a duplicate of one imported before, or
/// rejected.
struct ImportOutcome {
    std::size_t stored = 0;
    std::size_t duplicates = 0;
    std::vector<RejectedReading> rejected;
};

/// What robots report besides task requests: measurements and their own state. Implemented
/// over the database by the app (and by the open-possibility table it keeps in memory).
class FleetEvents {
public:
    virtual ~FleetEvents() = default;
    /// Decides on each measurement (services/measurement_admission.hpp), stores the admitted
    /// ones and updates the open possibilities. An error status (database away) means none
    /// of the admitted ones is stored; the rejected ones are never stored.
    virtual absl::StatusOr<IngestOutcome> ingest(std::span<const DoorObservation> batch) = 0;
    /// Stores history of `source` (a building's door log) as measurements, idempotently: a
    /// (source, id) imported before is a duplicate, also after a restart. Readings may be of
    /// any age but not from the future, and their door must exist.
    virtual absl::StatusOr<ImportOutcome> import_history(const std::string& source,
                                                         std::span<const HistoryReading> batch) = 0;
    /// Stores live readings of the fixed door sensor `sensor` (a door contact, or the gateway of
    /// many) like imported ones, under the source kSensorSourcePrefix + sensor and idempotent
    /// per reading id, but admitted as live measurements (never older than the horizon).
    virtual absl::StatusOr<ImportOutcome> report_sensor_readings(
        const std::string& sensor, std::span<const HistoryReading> batch) = 0;
    /// Counts a measurement the adapter refused before ingest (e.g. an unreadable timestamp).
    virtual void count_rejected(MeasurementRejection reason) = 0;
    /// Notes a connected robot's latest battery and pose; stored later, in a batch with the
    /// other robots' (FleetRecorder::flush_heartbeats), so a large fleet does not commit once
    /// per robot and second.
    virtual void robot_heartbeat(const domain::RobotId& robot, double battery_pct,
                                 domain::Pose2 pose) = 0;
    /// Writes the heartbeats noted since the last flush in one write (housekeeping calls it
    /// about every second).
    virtual absl::Status flush_heartbeats() = 0;
    /// Records a robot's last known battery, pose and connection now (connects, disconnects).
    virtual absl::Status robot_seen(const domain::RobotId& robot, double battery_pct,
                                    domain::Pose2 pose, bool connected,
                                    std::optional<domain::TaskId> current_task) = 0;
    /// Stores a connected robot's factsheet as received now (its received_at is set to the
    /// clock's now), replacing the one it had. NOT_FOUND for a robot never recorded.
    virtual absl::Status robot_factsheet(const domain::RobotId& robot,
                                         domain::RobotFactsheet factsheet) = 0;
};

}  // namespace roomwise::services
