#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "domain/building.hpp"
#include "domain/fleet_state.hpp"
#include "domain/task.hpp"
#include "services/ports/task_store.hpp"

namespace roomwise::memory {

/// services::TaskStore in process memory, with the semantics of db::TaskRepository (the
/// contract suite in tests/contract runs against both): claims are all-or-nothing under one
/// mutex, a claimed chain shares one attempt token, stale results are FAILED_PRECONDITION, failed
/// or expired execute tasks are requeued with services::retry_backoff. For unit tests and
/// simulations without a database. Thread-safe; nothing is persisted.
class MemoryTaskStore final : public services::TaskStore {
public:
    /// The doors and stations of `building` start unused / Free; room ids are checked like the
    /// database's foreign key (an unknown room is FAILED_PRECONDITION).
    explicit MemoryTaskStore(const domain::Building& building);

    absl::StatusOr<domain::Task> create_execute_task(const services::NewExecuteTask& task,
                                                     domain::Timestamp now) override;
    absl::StatusOr<std::vector<domain::Task>> create_chain(
        std::span<const services::NewExecuteTask> tasks, domain::Timestamp now) override;
    absl::StatusOr<domain::Task> get(domain::TaskId id) override;
    absl::StatusOr<std::vector<domain::Task>> running_tasks(const domain::RobotId& robot) override;
    absl::StatusOr<services::TaskPage> list(const services::TaskFilter& filter, int page_size,
                                            const std::string& page_token) override;
    absl::StatusOr<services::CancelResult> cancel(domain::TaskId id,
                                                  domain::Timestamp now) override;
    domain::AllocationSnapshot load_snapshot() override;
    absl::StatusOr<std::vector<domain::Task>> claim_execute(const domain::RobotId& robot,
                                                            std::span<const domain::TaskId> chain,
                                                            domain::Timestamp now,
                                                            std::chrono::seconds lease) override;
    absl::StatusOr<domain::Task> create_and_claim_gather(const domain::RobotId& robot,
                                                         domain::DoorId door, domain::Timestamp now,
                                                         std::chrono::seconds lease) override;
    absl::StatusOr<domain::Task> create_and_claim_charging(const domain::RobotId& robot,
                                                           domain::StationId station,
                                                           domain::Timestamp now,
                                                           std::chrono::seconds lease) override;
    absl::StatusOr<domain::Task> record_result(
        domain::TaskId id, std::int64_t attempt_token, services::TaskOutcome outcome,
        const std::string& reason, domain::Timestamp now,
        const std::optional<domain::TaskOdometry>& odometry = std::nullopt) override;
    absl::StatusOr<long> requeue_expired_leases(domain::Timestamp now) override;
    absl::StatusOr<long> renew_lease(const domain::RobotId& robot,
                                     domain::Timestamp until) override;
    [[nodiscard]] std::uint64_t changes() const override {
        return changes_.load(std::memory_order_acquire);
    }

    /// What db::MeasurementRepository's ingest does to the doors table: the door's status and
    /// last update follow its newest measurement (an older one arriving late changes nothing).
    /// False for an unknown door. Not a counted change (the database's measurement writes are
    /// not either: the snapshot cache bounds their staleness by age).
    bool update_door_status(domain::DoorId door, bool open, domain::Timestamp measured_at);
    /// The door as the doors table holds it now; nullopt for an unknown door.
    [[nodiscard]] std::optional<domain::DoorState> door_state(domain::DoorId door) const;
    /// Every door as the doors table holds it now, by id.
    [[nodiscard]] std::vector<domain::DoorState> doors() const;
    /// Every charging station's state now, by id.
    [[nodiscard]] std::vector<domain::StationState> stations() const;

    /// What the station reports (db::EnvironmentRepository::update_station_state, from the
    /// simulator's UpdateChargingStation): status, robot on it, its battery (percent) and the
    /// time until the station is free. NOT_FOUND for an unknown station, INVALID_ARGUMENT for an
    /// impossible state (as services::EnvironmentStore::update_station_state). Not a counted
    /// change.
    absl::Status update_station_state(domain::StationId station, domain::StationStatus status,
                                      const std::optional<domain::RobotId>& robot,
                                      double battery_level_pct, domain::Seconds remaining);

    /// Every task ever stored, by id (the evaluation's collection; the database lists them).
    [[nodiscard]] std::vector<domain::Task> all_tasks() const;

    /// When the lease of a Running task ends; nullopt otherwise or for an unknown id (tests).
    [[nodiscard]] std::optional<domain::Timestamp> lease_expires_at(domain::TaskId id) const;

private:
    struct Row {
        domain::Task task;
        std::optional<domain::Timestamp> lease_expires_at;
    };

    // All helpers expect mu_ held.
    absl::StatusOr<domain::Task> insert_execute(const services::NewExecuteTask& t,
                                                std::optional<domain::TaskId> dependency,
                                                domain::Timestamp now);
    void requeue(Row& row, domain::Timestamp now, const std::string& reason);
    void end(Row& row, domain::TaskStatus status, domain::Timestamp now, const std::string& reason);
    void release_target(const domain::Task& before);
    /// Keeps live_ in step with the row's status (call after every status change).
    void track(Row& row);
    domain::Task& insert_running(domain::TaskType type, int priority, domain::TargetId target,
                                 domain::Point2 position, const domain::RobotId& robot,
                                 domain::Timestamp now, std::chrono::seconds lease);

    mutable std::mutex mu_;
    std::map<domain::TaskId, Row> rows_;
    /// The rows whose status is not final (Pending, Running), by id: the snapshot, the lease
    /// renewal and the requeue walk these, not every task ever stored (a what-if week keeps
    /// tens of thousands of finished rows).
    std::map<domain::TaskId, Row*> live_;
    std::map<domain::DoorId, domain::DoorState> doors_;
    std::map<domain::StationId, domain::StationState> stations_;
    std::vector<domain::RoomId> rooms_;
    domain::TaskId next_task_id_ = 1;
    domain::TargetId next_custom_point_id_ = 1;
    std::int64_t next_attempt_token_ = 1;
    std::atomic<std::uint64_t> changes_{0};
};

}  // namespace roomwise::memory
