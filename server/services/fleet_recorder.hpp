#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <span>
#include <map>
#include <mutex>
#include <vector>

#include "allocator/open_possibility_table.hpp"
#include "domain/clock.hpp"
#include "services/fleet_events.hpp"
#include "services/recent_ids.hpp"
#include "services/ports/environment_store.hpp"
#include "services/ports/measurement_store.hpp"

namespace roomwise::services {

/// FleetEvents over a MeasurementStore and an EnvironmentStore (PostgreSQL in the server):
/// measurements are stored in batched transactions (which also update the open-possibility rows),
/// then mirrored into the in-memory table the allocator reads.
/// Concurrent ingest() calls are group-committed: while one call's transaction runs, the others
/// queue, and the next transaction stores all of them at once; each call returns once its own
/// measurements are durable (or failed). A measurement id a robot resends (after a lost ack) is
/// stored once while this process remembers it (the last kRememberPerRobot ids per robot).
/// Heartbeats are kept in memory and written by flush_heartbeats(), one statement for all.
/// Each measurement is admitted or refused on its own (services/measurement_admission.hpp).
class FleetRecorder final : public FleetEvents {
public:
    static constexpr std::size_t kRememberPerRobot = 1024;

    /// What else a recorder does besides storing and updating the table.
    struct Options {
        /// Which measurements are refused (each on its own).
        MeasurementAdmissionConfig admission;
        /// Called with each stored batch, after the table (e.g. a prediction::SharedPredictor).
        std::function<void(std::span<const domain::Measurement>)> on_stored;
    };

    FleetRecorder(MeasurementStore& measurements, EnvironmentStore& env,
                  allocator::OpenPossibilityTable& table, const domain::Clock& clock,
                  Options options = {});

    absl::StatusOr<IngestOutcome> ingest(std::span<const DoorObservation> batch) override;
    void count_rejected(MeasurementRejection reason) override;
    absl::StatusOr<ImportOutcome> import_history(const std::string& source,
                                                 std::span<const HistoryReading> batch) override;
    absl::StatusOr<ImportOutcome> report_sensor_readings(
        const std::string& sensor, std::span<const HistoryReading> batch) override;
    void robot_heartbeat(const domain::RobotId& robot, double battery_pct,
                         domain::Pose2 pose) override;
    absl::Status robot_seen(const domain::RobotId& robot, double battery_pct, domain::Pose2 pose,
                            bool connected, std::optional<domain::TaskId> current_task) override;
    absl::Status robot_factsheet(const domain::RobotId& robot,
                                 domain::RobotFactsheet factsheet) override;

    absl::Status flush_heartbeats() override;

    /// Measurements stored since start.
    [[nodiscard]] std::uint64_t ingested() const;
    /// Measurements rejected since start, by reason (index: MeasurementRejection).
    [[nodiscard]] std::uint64_t rejected(MeasurementRejection reason) const;

private:
    MeasurementStore& measurements_;
    EnvironmentStore& env_;
    allocator::OpenPossibilityTable& table_;
    const domain::Clock& clock_;
    Options options_;
    std::array<std::atomic<std::uint64_t>, 4> rejected_{};
    /// One ingest() call waiting for a group commit.
    struct Pending {
        std::vector<DoorObservation> batch;  ///< the admitted ones
        std::vector<domain::Measurement> fresh;
        bool done = false;
        absl::Status status;
        std::exception_ptr error;  ///< what the transaction threw, rethrown to every caller
    };
    /// Admits each reading (as `origin`), stores the admitted ones under `source` (once per id)
    /// and updates the table: import_history and report_sensor_readings.
    absl::StatusOr<ImportOutcome> store_sourced(const std::string& source,
                                                std::span<const HistoryReading> batch,
                                                MeasurementOrigin origin);
    /// Stores `group` in one transaction and completes its calls (the group's leader runs it).
    void commit_group(const std::vector<Pending*>& group);

    mutable std::mutex mu_;  // guards seen_, ingested_ and the table updates
    /// Per robot, its last kRememberPerRobot measurement ids (a fixed buffer each).
    std::map<domain::RobotId, RecentIds> seen_;
    std::uint64_t ingested_ = 0;

    std::mutex group_mu_;  // guards queue_ and leader_
    std::condition_variable group_cv_;
    std::vector<Pending*> queue_;
    bool leader_ = false;  ///< a call is running a group transaction

    std::mutex heartbeat_mu_;
    std::map<domain::RobotId, RobotHeartbeat> heartbeats_;
};

}  // namespace roomwise::services
