#pragma once

#include <span>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "domain/fleet_state.hpp"
#include "domain/geometry.hpp"
#include "domain/time.hpp"

namespace roomwise::services {

/// A connected robot's latest battery and pose, for EnvironmentStore::update_heartbeats.
struct RobotHeartbeat {
    domain::RobotId id;
    double battery_pct = 0.0;  ///< 0..100
    domain::Pose2 pose;
};

/// The robot writes the services make (db::EnvironmentRepository implements it).
class EnvironmentStore {
public:
    virtual ~EnvironmentStore() = default;

    /// Inserts or updates a robot's last known battery (percent) and pose.
    virtual absl::Status upsert_robot(const domain::RobotId& id, double battery_pct,
                                      const domain::Pose2& pose, bool connected,
                                      domain::Timestamp now) = 0;
    /// Updates the robots already known (connected, last seen `now`) in one write; returns how
    /// many changed.
    virtual absl::StatusOr<long> update_heartbeats(std::span<const RobotHeartbeat> beats,
                                                   domain::Timestamp now) = 0;
    /// Marks the connected robots last seen before `seen_before` disconnected (their stream and
    /// perhaps their server are gone); returns how many.
    virtual long mark_stale_robots_disconnected(domain::Timestamp seen_before) = 0;
};

}  // namespace roomwise::services
