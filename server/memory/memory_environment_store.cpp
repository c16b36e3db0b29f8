#include "memory/memory_environment_store.hpp"

#include <algorithm>

namespace roomwise::memory {

MemoryEnvironmentStore::MemoryEnvironmentStore(const domain::Building& building,
                                               MemoryTaskStore& tasks,
                                               const MemoryMeasurementStore& measurements)
    : rooms_(building.rooms), tasks_(tasks), measurements_(measurements) {
    std::sort(rooms_.begin(), rooms_.end(),
              [](const domain::Room& a, const domain::Room& b) { return a.id < b.id; });
}

std::vector<domain::Room> MemoryEnvironmentStore::list_rooms() { return rooms_; }

std::vector<domain::DoorState> MemoryEnvironmentStore::list_doors() { return tasks_.doors(); }

std::vector<domain::StationState> MemoryEnvironmentStore::list_stations() {
    return tasks_.stations();
}

std::vector<services::RobotRecord> MemoryEnvironmentStore::list_robots() {
    std::lock_guard lock(mu_);
    std::vector<services::RobotRecord> out;
    out.reserve(robots_.size());
    for (const auto& [id, r] : robots_) {
        services::RobotRecord rec{id, r.battery_pct, r.pose, r.connected, r.last_seen, {}};
        if (auto f = factsheets_.find(id); f != factsheets_.end()) rec.factsheet = f->second;
        out.push_back(std::move(rec));
    }
    return out;
}

std::vector<domain::OpenPossibility> MemoryEnvironmentStore::list_open_possibilities(
    const services::OpenPossibilityFilter& filter) {
    return measurements_.open_possibilities(filter);
}

absl::Status MemoryEnvironmentStore::update_station_state(
    domain::StationId id, domain::StationStatus status, const std::optional<domain::RobotId>& robot,
    double battery_level_pct, domain::Seconds remaining, domain::Timestamp /*now*/) {
    return tasks_.update_station_state(id, status, robot, battery_level_pct, remaining);
}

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

absl::Status MemoryEnvironmentStore::set_robot_factsheet(const domain::RobotId& id,
                                                         const domain::RobotFactsheet& factsheet) {
    std::lock_guard lock(mu_);
    if (!robots_.contains(id)) return absl::NotFoundError("robot '" + id + "' not found");
    factsheets_[id] = factsheet;
    return absl::OkStatus();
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
