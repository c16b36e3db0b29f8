#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <vector>

#include "domain/building.hpp"
#include "domain/fleet_state.hpp"
#include "memory/memory_measurement_store.hpp"
#include "memory/memory_task_store.hpp"
#include "services/ports/environment_store.hpp"

namespace roomwise::memory {

/// services::EnvironmentStore in process memory, with the semantics of
/// db::EnvironmentRepository (tests/contract): upsert_robot inserts or replaces a robot,
/// update_heartbeats changes only robots already known and counts them,
/// mark_stale_robots_disconnected disconnects the connected robots last seen before the
/// given time and counts them, set_robot_factsheet keeps a known robot's factsheet apart from
/// the rows the others replace (so they leave it alone). Rooms are the building's; doors and stations are those of
/// `tasks` (where claims and measurements change them), open possibilities those
/// `measurements` taught. Thread-safe.
class MemoryEnvironmentStore final : public services::EnvironmentStore {
public:
    struct Robot {
        double battery_pct = 0.0;
        domain::Pose2 pose;
        bool connected = false;
        domain::Timestamp last_seen{};
    };

    /// `tasks` and `measurements` must outlive this store.
    MemoryEnvironmentStore(const domain::Building& building, MemoryTaskStore& tasks,
                           const MemoryMeasurementStore& measurements);

    std::vector<domain::Room> list_rooms() override;
    std::vector<domain::DoorState> list_doors() override;
    std::vector<domain::StationState> list_stations() override;
    std::vector<services::RobotRecord> list_robots() override;
    std::vector<domain::OpenPossibility> list_open_possibilities(
        const services::OpenPossibilityFilter& filter) override;
    absl::Status update_station_state(domain::StationId id, domain::StationStatus status,
                                      const std::optional<domain::RobotId>& robot,
                                      double battery_level_pct, domain::Seconds remaining,
                                      domain::Timestamp now) override;

    absl::Status upsert_robot(const domain::RobotId& id, double battery_pct,
                              const domain::Pose2& pose, bool connected,
                              domain::Timestamp now) override;
    absl::StatusOr<long> update_heartbeats(std::span<const services::RobotHeartbeat> beats,
                                           domain::Timestamp now) override;
    long mark_stale_robots_disconnected(domain::Timestamp seen_before) override;
    absl::Status set_robot_factsheet(const domain::RobotId& id,
                                     const domain::RobotFactsheet& factsheet) override;

    /// The robot as last written; nullopt for an unknown id.
    [[nodiscard]] std::optional<Robot> robot(const domain::RobotId& id) const;

private:
    std::vector<domain::Room> rooms_;  ///< by id
    MemoryTaskStore& tasks_;
    const MemoryMeasurementStore& measurements_;
    mutable std::mutex mu_;
    std::map<domain::RobotId, Robot> robots_;
    std::map<domain::RobotId, domain::RobotFactsheet> factsheets_;  ///< known robots only
};

}  // namespace roomwise::memory
