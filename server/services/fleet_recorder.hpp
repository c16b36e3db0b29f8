#pragma once

#include <deque>
#include <map>
#include <mutex>
#include <set>

#include "allocator/open_possibility_table.hpp"
#include "db/environment_repository.hpp"
#include "db/measurement_repository.hpp"
#include "domain/clock.hpp"
#include "services/fleet_events.hpp"

namespace roomwise::services {

/// FleetEvents over PostgreSQL: measurements are stored in one batched transaction per feedback
/// message (which also updates the open-possibility rows), then mirrored into the in-memory
/// table the allocator reads. A measurement id a robot resends (after a lost ack) is stored once
/// while this process remembers it (the last kRememberPerRobot ids per robot).
class FleetRecorder final : public FleetEvents {
public:
    static constexpr std::size_t kRememberPerRobot = 1024;

    FleetRecorder(db::MeasurementRepository& measurements, db::EnvironmentRepository& env,
                  allocator::OpenPossibilityTable& table, const domain::Clock& clock);

    absl::StatusOr<std::size_t> ingest(std::span<const DoorObservation> batch) override;
    absl::Status robot_seen(const domain::RobotId& robot, double battery_pct, domain::Pose2 pose,
                            bool connected, std::optional<domain::TaskId> current_task) override;

    /// Measurements stored since start.
    [[nodiscard]] std::uint64_t ingested() const;

private:
    struct Seen {
        std::set<std::uint64_t> ids;
        std::deque<std::uint64_t> order;
    };
    db::MeasurementRepository& measurements_;
    db::EnvironmentRepository& env_;
    allocator::OpenPossibilityTable& table_;
    const domain::Clock& clock_;
    mutable std::mutex mu_;
    std::map<domain::RobotId, Seen> seen_;
    std::uint64_t ingested_ = 0;
};

}  // namespace roomwise::services
