#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "domain/fleet_state.hpp"
#include "domain/task.hpp"

namespace roomwise::services {

/// A user's execute task before it is stored (thesis table 3.1: target any point, priority 2..4).
struct NewExecuteTask {
    domain::Point2 target;
    std::optional<domain::RoomId> target_room;  ///< nullopt: corridor
    int priority = domain::kMinExecutePriority;
    std::optional<domain::Timestamp> earliest_start;
    std::optional<domain::TaskId> dependency;  ///< an existing execute task
    std::string description;
    /// Finish by then if at all possible (domain::Task::deadline); nullopt: none.
    std::optional<domain::Timestamp> deadline;
};

/// Result of `cancel`: the task after the change, and the robot to tell when it was running.
struct CancelResult {
    domain::Task task;
    /// The robot holding the task (or one of its canceled dependents), to be told.
    std::optional<domain::RobotId> notify_robot;
    /// The canceled tasks that robot was running.
    std::vector<domain::TaskId> notify_task_ids;
    /// The unfinished tasks that depended on it (the rest of its chain), canceled with it.
    std::vector<domain::Task> dependents;
};

/// Filter of TaskStore::list; unset fields match everything. Time bounds: created_after
/// inclusive, created_before exclusive.
struct TaskFilter {
    std::optional<domain::TaskStatus> status;
    std::optional<domain::TaskType> type;
    std::optional<domain::RobotId> robot_id;
    std::optional<domain::Timestamp> created_after;
    std::optional<domain::Timestamp> created_before;
};

/// One page of TaskStore::list (AIP-158): `next_page_token` empty on the last page.
struct TaskPage {
    std::vector<domain::Task> tasks;
    std::string next_page_token;
};

/// How a robot reports a task ended (thesis table 4.5).
enum class TaskOutcome { kSucceeded, kFailed, kCanceled };

/// True for the status a claim returns when another server or thread took the task first
/// (ABORTED); the caller re-reads the snapshot and decides again.
[[nodiscard]] inline bool is_lost_race(const absl::Status& s) { return absl::IsAborted(s); }

/// Retry back-off of a failed or expired execute task (docs/decisions.md): it is not offered
/// again for 30 s x 2^attempts (attempts before this failure), at most 30 min, so a robot is not
/// sent straight back to a door it has just found closed.
[[nodiscard]] inline std::chrono::seconds retry_backoff(int attempts_before) {
    constexpr std::int64_t kMaxS = 1800;
    if (attempts_before >= 6) return std::chrono::seconds(kMaxS);  // 30 * 2^6 > 1800
    const std::int64_t s = 30LL << (attempts_before < 0 ? 0 : attempts_before);
    return std::chrono::seconds(s < kMaxS ? s : kMaxS);
}

/// The tasks the services hand out, as they need them (the port db::TaskRepository and
/// MemoryTaskStore implement; tests/contract checks both against one suite).
/// Expected failures are statuses: NOT_FOUND (no such task/door/station), FAILED_PRECONDITION
/// (wrong state, stale attempt token), INVALID_ARGUMENT (bad input), ABORTED (lost race: re-read
/// and decide again; `is_lost_race`). Broken infrastructure throws StoreUnavailable or
/// StoreFailure (services/ports/store_errors.hpp).
/// All members are safe to call concurrently.
class TaskStore {
public:
    virtual ~TaskStore() = default;

    static constexpr int kDefaultPageSize = 50;
    static constexpr int kMaxPageSize = 1000;

    /// Stores a Pending execute task on a new custom point (position + room).
    virtual absl::StatusOr<domain::Task> create_execute_task(const NewExecuteTask& task,
                                                             domain::Timestamp now) = 0;
    /// Stores the tasks all-or-nothing, each depending on the previous one (the first on its
    /// own `dependency`, if set; later `dependency` fields are ignored).
    virtual absl::StatusOr<std::vector<domain::Task>> create_chain(
        std::span<const NewExecuteTask> tasks, domain::Timestamp now) = 0;

    /// NOT_FOUND for an unknown id.
    virtual absl::StatusOr<domain::Task> get(domain::TaskId id) = 0;

    /// The Running tasks `robot` holds, by (created_at, id): what a reconnecting robot is told
    /// it still holds, or loses.
    virtual absl::StatusOr<std::vector<domain::Task>> running_tasks(
        const domain::RobotId& robot) = 0;

    /// Tasks ordered by (created_at, id), keyset-paginated: a walk sees every task that existed
    /// when it started exactly once, whatever is inserted meanwhile. `page_size` 0 means
    /// kDefaultPageSize, larger than kMaxPageSize is capped, negative is INVALID_ARGUMENT; the
    /// token is opaque (services/ports/page_token.hpp), one the store did not make is
    /// INVALID_ARGUMENT.
    virtual absl::StatusOr<TaskPage> list(const TaskFilter& filter, int page_size,
                                          const std::string& page_token) = 0;

    /// Pending -> Canceled. Running -> Canceled with `notify_robot` set and a new attempt token
    /// (its result will be stale); a gather/charging task frees its door/station.
    /// Finished -> FAILED_PRECONDITION. Its unfinished (Pending or Running) dependents, directly
    /// or through others, are canceled too (a Running one with a new token), in id order, with
    /// last_error "canceled: its prerequisite task <id> was canceled"; `notify_task_ids` names
    /// the canceled tasks `notify_robot` runs (the task first when it was running, else the first
    /// running dependent's robot).
    virtual absl::StatusOr<CancelResult> cancel(domain::TaskId id, domain::Timestamp now) = 0;

    /// What the allocator decides on, read in one consistent snapshot: pending execute tasks by
    /// (created_at, id), the unfinished prerequisites they name, doors and stations by id.
    virtual domain::AllocationSnapshot load_snapshot() = 0;

    /// Hands the execute tasks `chain` (in order) to `robot`: all Pending -> Running with one
    /// fresh attempt token for the whole chain and `lease_expires_at = now + lease`. If any is no
    /// longer Pending or is being claimed by someone else, nothing changes and ABORTED (lost
    /// race) is returned. INVALID_ARGUMENT for an empty chain, an empty robot id or a repeat.
    virtual absl::StatusOr<std::vector<domain::Task>> claim_execute(
        const domain::RobotId& robot, std::span<const domain::TaskId> chain, domain::Timestamp now,
        std::chrono::seconds lease) = 0;
    /// Creates a Running gather task for `door` and marks the door is_used. ABORTED when the door
    /// is already used, NOT_FOUND for an unknown door.
    virtual absl::StatusOr<domain::Task> create_and_claim_gather(const domain::RobotId& robot,
                                                                 domain::DoorId door,
                                                                 domain::Timestamp now,
                                                                 std::chrono::seconds lease) = 0;
    /// Creates a Running charging task and reserves the station (Free -> Reserved). ABORTED when
    /// the station is not free, NOT_FOUND for an unknown station.
    virtual absl::StatusOr<domain::Task> create_and_claim_charging(const domain::RobotId& robot,
                                                                   domain::StationId station,
                                                                   domain::Timestamp now,
                                                                   std::chrono::seconds lease) = 0;

    /// A robot's result. Succeeded -> RanToCompletion. Failed execute -> Pending again with
    /// attempts + 1, `reason` in last_error and `earliest_start` moved by retry_backoff.
    /// Failed gather/charging -> Error; Canceled -> Canceled; both free the door/station.
    /// FAILED_PRECONDITION when `attempt_token` is not the task's current one or the task is not
    /// Running (a stale or duplicate result). `odometry` is added to the task's sums (a stale
    /// result adds nothing).
    virtual absl::StatusOr<domain::Task> record_result(
        domain::TaskId id, std::int64_t attempt_token, TaskOutcome outcome,
        const std::string& reason, domain::Timestamp now,
        const std::optional<domain::TaskOdometry>& odometry = std::nullopt) = 0;

    /// Running tasks whose lease ended before `now`: execute tasks go back to Pending
    /// (attempts + 1, back-off as record_result), gather/charging tasks become Error and free
    /// their door/station. Returns how many tasks changed.
    virtual absl::StatusOr<long> requeue_expired_leases(domain::Timestamp now) = 0;
    /// Extends the lease of every task `robot` runs to `until`; returns how many.
    virtual absl::StatusOr<long> renew_lease(const domain::RobotId& robot,
                                             domain::Timestamp until) = 0;

    /// Counts this store's writes that may change what load_snapshot returns (all but
    /// renew_lease, and requeue_expired_leases only when it changed something), each counted
    /// once it has ended, committed or not. A snapshot loaded after the counter reached n shows
    /// every such write counted up to n.
    [[nodiscard]] virtual std::uint64_t changes() const = 0;
};

}  // namespace roomwise::services
