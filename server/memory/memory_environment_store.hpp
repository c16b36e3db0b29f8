#pragma once

#include <map>
#include <mutex>
#include <optional>

#include "domain/fleet_state.hpp"
#include "services/ports/environment_store.hpp"

namespace roomwise::memory {

/// services::EnvironmentStore in process memory, with the semantics of
/// db::EnvironmentRepository (tests/contract): upsert_robot inserts or replaces a robot,
/// update_heartbeats changes only robots already known and counts them,
/// mark_stale_robots_disconnected disconnects the connected robots last seen before the
/// given time and counts them. Thread-safe.
class MemoryEnvironmentStore final : public services::EnvironmentStore {
public:
    struct Robot {
        double battery_pct = 0.0;
        domain::Pose2 pose;
        bool connected = false;
        domain::Timestamp last_seen{};
    };

    absl::Status upsert_robot(const domain::RobotId& id, double battery_pct,
                              const domain::Pose2& pose, bool connected,
                              domain::Timestamp now) override;
    absl::StatusOr<long> update_heartbeats(std::span<const services::RobotHeartbeat> beats,
                                           domain::Timestamp now) override;
    long mark_stale_robots_disconnected(domain::Timestamp seen_before) override;

    /// The robot as last written; nullopt for an unknown id.
    [[nodiscard]] std::optional<Robot> robot(const domain::RobotId& id) const;

private:
    mutable std::mutex mu_;
    std::map<domain::RobotId, Robot> robots_;
};

}  // namespace roomwise::memory
