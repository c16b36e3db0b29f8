#pragma once

#include <optional>
#include <span>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "domain/building.hpp"
#include "domain/fleet_state.hpp"
#include "domain/geometry.hpp"
#include "domain/open_possibility.hpp"
#include "domain/robot_factsheet.hpp"
#include "domain/time.hpp"

namespace roomwise::services {

/// A connected robot's latest battery and pose, for EnvironmentStore::update_heartbeats.
struct RobotHeartbeat {
    domain::RobotId id;
    double battery_pct = 0.0;  ///< 0..100
    domain::Pose2 pose;
};

/// A robot as the store holds it (last request or heartbeat).
struct RobotRecord {
    domain::RobotId id;
    std::optional<double> battery_pct;  ///< 0..100; nullopt: never reported
    std::optional<domain::Pose2> pose;
    bool connected = false;
    std::optional<domain::Timestamp> last_seen;
    /// What the robot said it is (set_robot_factsheet); nullopt: it never sent one.
    std::optional<domain::RobotFactsheet> factsheet;
};

/// Filter of EnvironmentStore::list_open_possibilities; unset fields match everything.
struct OpenPossibilityFilter {
    std::optional<domain::DoorId> door_id;
    std::optional<int> iso_weekday;  ///< 1..7
};

/// The environment as the API shows it (rooms, doors, stations, robots, learned open
/// possibilities) and the writes that follow robots and stations (db::EnvironmentRepository and
/// memory::MemoryEnvironmentStore implement it; tests/contract checks both). Lists are ordered
/// by id. Broken infrastructure throws (services/ports/store_errors.hpp).
class EnvironmentStore {
public:
    virtual ~EnvironmentStore() = default;

    virtual std::vector<domain::Room> list_rooms() = 0;
    /// Each door with its status and last update (its newest measurement) and whether a gather
    /// task uses it.
    virtual std::vector<domain::DoorState> list_doors() = 0;
    virtual std::vector<domain::StationState> list_stations() = 0;
    virtual std::vector<RobotRecord> list_robots() = 0;
    /// Every slot of the open-possibility table (thesis table 3.4), ordered by door, weekday,
    /// slot start: its prior, its counts and its learned possibility.
    virtual std::vector<domain::OpenPossibility> list_open_possibilities(
        const OpenPossibilityFilter& filter) = 0;

    /// Sets a station's state as its node reports it. NOT_FOUND for an unknown station,
    /// INVALID_ARGUMENT when the state is impossible (Free with a robot, busy without one,
    /// battery outside 0..100 percent, negative remaining time).
    virtual absl::Status update_station_state(domain::StationId id, domain::StationStatus status,
                                              const std::optional<domain::RobotId>& robot,
                                              double battery_level_pct, domain::Seconds remaining,
                                              domain::Timestamp now) = 0;

    /// Inserts or updates a robot's last known battery (percent) and pose.
    virtual absl::Status upsert_robot(const domain::RobotId& id, double battery_pct,
                                      const domain::Pose2& pose, bool connected,
                                      domain::Timestamp now) = 0;
    /// Stores the factsheet of a known robot (received_at as given), replacing the one it had;
    /// upsert_robot and heartbeats leave it alone. NOT_FOUND for a robot the store does not
    /// know (a robot's row is written when it connects, before its factsheet).
    virtual absl::Status set_robot_factsheet(const domain::RobotId& id,
                                             const domain::RobotFactsheet& factsheet) = 0;
    /// Updates the robots already known (connected, last seen `now`) in one write; returns how
    /// many changed.
    virtual absl::StatusOr<long> update_heartbeats(std::span<const RobotHeartbeat> beats,
                                                   domain::Timestamp now) = 0;
    /// Marks the connected robots last seen before `seen_before` disconnected (their stream and
    /// perhaps their server are gone); returns how many.
    virtual long mark_stale_robots_disconnected(domain::Timestamp seen_before) = 0;
};

}  // namespace roomwise::services
