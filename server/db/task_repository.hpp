#pragma once

#include <atomic>
#include <chrono>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "db/connection_pool.hpp"
#include "domain/fleet_state.hpp"
#include "domain/task.hpp"
#include "services/ports/task_store.hpp"

namespace roomwise::db {

using services::CancelResult;
using services::NewExecuteTask;
using services::TaskFilter;
using services::TaskOutcome;
using services::TaskPage;

/// One group of `count_by_status_and_type`.
struct TaskCount {
    domain::TaskStatus status = domain::TaskStatus::kPending;
    domain::TaskType type = domain::TaskType::kExecute;
    std::int64_t count = 0;
};

/// Tasks in PostgreSQL. Every status change is one transaction; claims lock the task rows
/// (`FOR UPDATE SKIP LOCKED`) so no two servers or threads hand out one task twice.
/// Expected failures are statuses: NOT_FOUND (no such task/door/station), FAILED_PRECONDITION
/// (wrong state, stale attempt token), INVALID_ARGUMENT (bad input or a CHECK constraint),
/// ABORTED (lost race: re-read and decide again; `is_lost_race`). Connection loss throws
/// DatabaseUnavailable (a services::StoreUnavailable).
class TaskRepository final : public services::TaskStore {
public:
    explicit TaskRepository(ConnectionPool& pool) : pool_(pool) {}

    /// Stores a custom point (position + room) and a Pending execute task on it.
    absl::StatusOr<domain::Task> create_execute_task(const NewExecuteTask& task,
                                                     domain::Timestamp now) override;
    /// Stores the tasks in one transaction, each depending on the previous one (the first on
    /// its own `dependency`, if set; later `dependency` fields are ignored).
    absl::StatusOr<std::vector<domain::Task>> create_chain(std::span<const NewExecuteTask> tasks,
                                                           domain::Timestamp now) override;

    absl::StatusOr<domain::Task> get(domain::TaskId id) override;

    /// The robot's Running tasks, walked through `list` (every page).
    absl::StatusOr<std::vector<domain::Task>> running_tasks(const domain::RobotId& robot) override;

    /// Tasks ordered by (created_at, id), keyset-paginated: a walk sees every row that existed
    /// when it started exactly once, whatever is inserted meanwhile. `page_size` 0 means
    /// kDefaultPageSize, larger than kMaxPageSize is capped; the token is opaque.
    absl::StatusOr<TaskPage> list(const TaskFilter& filter, int page_size,
                                  const std::string& page_token) override;

    /// How many tasks there are per (status, type); groups without tasks are left out.
    /// Serves /metrics and the dashboard's counters.
    std::vector<TaskCount> count_by_status_and_type();

    /// How many tasks have missed their deadline as of `now` (domain::missed_deadline): finished
    /// after it, or unfinished with it passed. Serves /metrics.
    std::int64_t count_deadline_misses(domain::Timestamp now);

    /// Pending -> Canceled. Running -> Canceled with `notify_robot` set (its result will be
    /// stale); a gather/charging task frees its door/station. Finished -> FAILED_PRECONDITION.
    /// Its unfinished dependents (the rest of a chain) are canceled too, with a last_error
    /// naming it: they could never run in order without it.
    absl::StatusOr<CancelResult> cancel(domain::TaskId id, domain::Timestamp now) override;

    /// What the allocator decides on, read in one consistent (repeatable-read) snapshot.
    domain::AllocationSnapshot load_snapshot() override;

    /// Hands the execute tasks `chain` (in order) to `robot`: all Pending -> Running with a
    /// fresh attempt token and `lease_expires_at = now + lease`. If any is no longer Pending or
    /// is being claimed by someone else, nothing changes and ABORTED (lost race) is returned.
    absl::StatusOr<std::vector<domain::Task>> claim_execute(const domain::RobotId& robot,
                                                            std::span<const domain::TaskId> chain,
                                                            domain::Timestamp now,
                                                            std::chrono::seconds lease) override;
    /// Creates a Running gather task for `door` and marks the door is_used. ABORTED when the door
    /// is already used, NOT_FOUND for an unknown door.
    absl::StatusOr<domain::Task> create_and_claim_gather(const domain::RobotId& robot,
                                                         domain::DoorId door, domain::Timestamp now,
                                                         std::chrono::seconds lease) override;
    /// Creates a Running charging task and reserves the station (Free -> Reserved). ABORTED when
    /// the station is not free, NOT_FOUND for an unknown station.
    absl::StatusOr<domain::Task> create_and_claim_charging(const domain::RobotId& robot,
                                                           domain::StationId station,
                                                           domain::Timestamp now,
                                                           std::chrono::seconds lease) override;

    /// A robot's result. Succeeded -> RanToCompletion. Failed execute -> Pending again with
    /// attempts + 1 and `reason` in last_error. Failed gather/charging -> Error; Canceled ->
    /// Canceled; both free the door/station. FAILED_PRECONDITION when `attempt_token` is not the
    /// task's current one or the task is not Running (a stale or duplicate result).
    /// `odometry`, what the robot reported driving for this task in this attempt, is added to the
    /// task's sums in the same transaction (a stale result adds nothing).
    absl::StatusOr<domain::Task> record_result(
        domain::TaskId id, std::int64_t attempt_token, TaskOutcome outcome,
        const std::string& reason, domain::Timestamp now,
        const std::optional<domain::TaskOdometry>& odometry = std::nullopt) override;

    /// Running tasks whose lease ended before `now`: execute tasks go back to Pending
    /// (attempts + 1), gather/charging tasks become Error and free their door/station.
    /// Returns how many tasks changed.
    absl::StatusOr<long> requeue_expired_leases(domain::Timestamp now) override;
    /// Extends the lease of every task `robot` runs to `until`; returns how many.
    absl::StatusOr<long> renew_lease(const domain::RobotId& robot,
                                     domain::Timestamp until) override;

    /// Counts this repository's writes that may change what load_snapshot returns (all but
    /// renew_lease), each counted once its transaction has ended, committed or not. A snapshot
    /// loaded after the counter reached n shows every such write counted up to n.
    [[nodiscard]] std::uint64_t changes() const override {
        return changes_.load(std::memory_order_acquire);
    }
    /// Counts a write another server committed (a ChangeListener saw its notification), so the
    /// next snapshot is loaded after it.
    void note_external_change() { changes_.fetch_add(1, std::memory_order_acq_rel); }

private:
    /// Counts a write when it goes out of scope, after the transaction's commit (or failure).
    class CountChange {
    public:
        explicit CountChange(std::atomic<std::uint64_t>& n) : n_(n) {}
        ~CountChange() {
            if (!cancelled_) n_.fetch_add(1, std::memory_order_acq_rel);
        }
        CountChange(const CountChange&) = delete;
        CountChange& operator=(const CountChange&) = delete;
        void cancel() { cancelled_ = true; }  ///< the write changed nothing after all

    private:
        std::atomic<std::uint64_t>& n_;
        bool cancelled_ = false;
    };

    ConnectionPool& pool_;
    std::atomic<std::uint64_t> changes_{0};
};

}  // namespace roomwise::db
