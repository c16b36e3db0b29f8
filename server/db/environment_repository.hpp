#pragma once

#include <optional>
#include <string>
#include <span>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "db/connection_pool.hpp"
#include "domain/building.hpp"
#include "domain/fleet_state.hpp"
#include "domain/open_possibility.hpp"
#include "services/ports/environment_store.hpp"

namespace roomwise::db {

using services::OpenPossibilityFilter;
using services::RobotRecord;

/// Read access to the environment (rooms, doors, stations, robots, open possibilities) and the
/// writes that follow robots and stations.
class EnvironmentRepository final : public services::EnvironmentStore {
public:
    explicit EnvironmentRepository(ConnectionPool& pool) : pool_(pool) {}

    std::vector<domain::Room> list_rooms() override;
    std::vector<domain::DoorState> list_doors() override;
    std::vector<domain::StationState> list_stations() override;
    std::vector<RobotRecord> list_robots() override;
    /// Ordered by door, weekday, slot start.
    std::vector<domain::OpenPossibility> list_open_possibilities(
        const OpenPossibilityFilter& filter = {}) override;

    /// Sets a station's state as its node reports it. NOT_FOUND for an unknown station,
    /// INVALID_ARGUMENT when the state breaks a constraint (e.g. Free with a robot).
    absl::Status update_station_state(domain::StationId id, domain::StationStatus status,
                                      const std::optional<domain::RobotId>& robot,
                                      double battery_level_pct, domain::Seconds remaining,
                                      domain::Timestamp now) override;

    /// Inserts or updates a robot's last known battery (percent) and pose.
    absl::Status upsert_robot(const domain::RobotId& id, double battery_pct,
                              const domain::Pose2& pose, bool connected,
                              domain::Timestamp now) override;
    /// A connected robot's latest battery and pose, for update_heartbeats.
    using Heartbeat = services::RobotHeartbeat;
    /// Updates the rows of robots already known (connected = true, last_seen = now) in one
    /// statement and one asynchronous commit; returns how many rows changed.
    absl::StatusOr<long> update_heartbeats(std::span<const Heartbeat> beats,
                                           domain::Timestamp now) override;
    /// A known robot's factsheet (one row in robot_factsheets, replaced whole); NOT_FOUND if the
    /// robot is unknown.
    absl::Status set_robot_factsheet(const domain::RobotId& id,
                                     const domain::RobotFactsheet& factsheet) override;
    /// Marks a robot disconnected (stream closed); NOT_FOUND if unknown.
    absl::Status set_robot_connected(const domain::RobotId& id, bool connected,
                                     domain::Timestamp now);
    /// Robots still marked connected but not heard of since `seen_before` (e.g. their server
    /// crashed) become disconnected; returns how many.
    long mark_stale_robots_disconnected(domain::Timestamp seen_before) override;

private:
    ConnectionPool& pool_;
};

}  // namespace roomwise::db
