#include "services/fleet_recorder.hpp"

namespace roomwise::services {

FleetRecorder::FleetRecorder(db::MeasurementRepository& measurements,
                             db::EnvironmentRepository& env, allocator::OpenPossibilityTable& table,
                             const domain::Clock& clock)
    : measurements_(measurements), env_(env), table_(table), clock_(clock) {}

absl::StatusOr<std::size_t> FleetRecorder::ingest(std::span<const DoorObservation> batch) {
    std::vector<domain::Measurement> fresh;
    {
        std::lock_guard lock(mu_);
        for (const auto& o : batch) {
            auto& seen = seen_[o.robot_id];
            if (o.measurement_id != 0 && seen.ids.contains(o.measurement_id)) continue;
            domain::Measurement m;
            m.door_id = o.door_id;
            m.robot_id = o.robot_id;
            m.measured_at = o.measured_at;
            m.open = o.open;
            fresh.push_back(m);
        }
    }
    if (fresh.empty()) return std::size_t{0};
    auto report = measurements_.ingest(fresh, clock_.now());
    if (!report.ok()) return report.status();
    std::lock_guard lock(mu_);
    for (const auto& m : fresh) table_.record(m.door_id, m.measured_at, m.open);
    for (const auto& o : batch) {
        if (o.measurement_id == 0) continue;
        auto& seen = seen_[o.robot_id];
        if (seen.ids.insert(o.measurement_id).second) {
            seen.order.push_back(o.measurement_id);
            if (seen.order.size() > kRememberPerRobot) {
                seen.ids.erase(seen.order.front());
                seen.order.pop_front();
            }
        }
    }
    ingested_ += static_cast<std::uint64_t>(report->stored);
    return static_cast<std::size_t>(report->stored);
}

absl::Status FleetRecorder::robot_seen(const domain::RobotId& robot, double battery_pct,
                                       domain::Pose2 pose, bool connected,
                                       std::optional<domain::TaskId>) {
    return env_.upsert_robot(robot, battery_pct, pose, connected, clock_.now());
}

std::uint64_t FleetRecorder::ingested() const {
    std::lock_guard lock(mu_);
    return ingested_;
}

}  // namespace roomwise::services
