#include "memory/memory_environment_store.hpp"

namespace roomwise::memory {

absl::Status MemoryEnvironmentStore::upsert_robot(const domain::RobotId& id, double battery_pct,
                                                  const domain::Pose2& pose, bool connected,
                                                  domain::Timestamp now) {
    std::lock_guard lock(mu_);
    robots_[id] = Robot{battery_pct, pose, connected, now};
    return absl::OkStatus();
}

absl::StatusOr<long> MemoryEnvironmentStore::update_heartbeats(
    std::span<const services::RobotHeartbeat> beats, domain::Timestamp now) {
    std::lock_guard lock(mu_);
    long changed = 0;
    for (const auto& b : beats) {
        const auto it = robots_.find(b.id);
        if (it == robots_.end()) continue;
        it->second = Robot{b.battery_pct, b.pose, true, now};
        ++changed;
    }
    return changed;
}

std::optional<MemoryEnvironmentStore::Robot> MemoryEnvironmentStore::robot(
    const domain::RobotId& id) const {
    std::lock_guard lock(mu_);
    const auto it = robots_.find(id);
    if (it == robots_.end()) return std::nullopt;
    return it->second;
}

long MemoryEnvironmentStore::mark_stale_robots_disconnected(domain::Timestamp seen_before) {
    std::lock_guard lock(mu_);
    long n = 0;
    for (auto& [id, r] : robots_) {
        if (r.connected && r.last_seen < seen_before) {
            r.connected = false;
            ++n;
        }
    }
    return n;
}

}  // namespace roomwise::memory
