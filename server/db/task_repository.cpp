#include "db/task_repository.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "absl/strings/escaping.h"
#include "services/ports/page_token.hpp"
#include "db/row_mapping.hpp"
#include "db/run_transaction.hpp"

namespace roomwise::db {
namespace {

using domain::Task;
using domain::TaskStatus;
using domain::TaskType;
using domain::Timestamp;

inline constexpr Statement kSelectTask{"select_task",
                                       "SELECT " ROOMWISE_TASK_COLUMNS " FROM tasks WHERE id = $1"};
inline constexpr Statement kSelectTaskForUpdate{"select_task_for_update",
                                                "SELECT " ROOMWISE_TASK_COLUMNS
                                                " FROM tasks WHERE id = $1 FOR UPDATE"};
inline constexpr Statement kLockDependency{"lock_dependency",
                                           "SELECT type FROM tasks WHERE id = $1 FOR SHARE"};

// $1 x, $2 y, $3 room, $4 priority, $5 dependency, $6 description, $7 earliest_start, $8 now,
// $9 deadline.
inline constexpr Statement kInsertExecuteTask{
    "insert_execute_task",
    "WITH pos AS (INSERT INTO positions (x_m, y_m, room_id) VALUES ($1, $2, $3) RETURNING id),"
    " cp AS (INSERT INTO custom_points (position_id) SELECT id FROM pos RETURNING id)"
    " INSERT INTO tasks (type, status, priority, custom_point_id, target_x_m, target_y_m,"
    "  target_room_id, dependency, description, earliest_start, created_at, updated_at, deadline)"
    " SELECT 'Execute', 'Pending', $4, cp.id, $1, $2, $3, $5, $6, $7, $8, $8, $9 FROM cp"
    " RETURNING " ROOMWISE_TASK_COLUMNS};

// $1 status, $2 type, $3 robot, $4 created_after, $5 created_before, $6/$7 cursor, $8 limit.
inline constexpr Statement kListTasks{
    "list_tasks", "SELECT " ROOMWISE_TASK_COLUMNS
                  " FROM tasks"
                  " WHERE ($1::text IS NULL OR status = $1)"
                  "  AND ($2::text IS NULL OR type = $2)"
                  "  AND ($3::text IS NULL OR robot_id = $3)"
                  "  AND ($4::timestamptz IS NULL OR created_at >= $4)"
                  "  AND ($5::timestamptz IS NULL OR created_at < $5)"
                  "  AND ($6::timestamptz IS NULL OR (created_at, id) > ($6, $7::bigint))"
                  " ORDER BY created_at, id LIMIT $8"};

inline constexpr Statement kCountTasksByStatusAndType{
    "count_tasks_by_status_and_type",
    "SELECT status, type, count(*) FROM tasks GROUP BY status, type ORDER BY status, type"};

// domain::missed_deadline in SQL. $1 now.
inline constexpr Statement kCountDeadlineMisses{
    "count_deadline_misses",
    "SELECT count(*) FROM tasks WHERE deadline IS NOT NULL AND deadline < $1"
    " AND (status IN ('Pending', 'Running') OR finish_time > deadline)"};

// A canceled running task gets a new attempt token so the robot's late result is stale.
inline constexpr Statement kCancelTask{
    "cancel_task",
    "UPDATE tasks SET status = 'Canceled', finish_time = $2, updated_at = $2,"
    " lease_expires_at = NULL,"
    " attempt_token = CASE WHEN status = 'Running' THEN nextval('task_attempt_tokens')"
    "  ELSE attempt_token END"
    " WHERE id = $1 RETURNING " ROOMWISE_TASK_COLUMNS};

// The unfinished tasks that depend on $1, directly or through others (the rest of its chain).
inline constexpr Statement kSelectUnfinishedDependents{
    "select_unfinished_dependents",
    "WITH RECURSIVE dependents(id) AS ("
    "  SELECT id FROM tasks WHERE dependency = $1"
    "  UNION SELECT t.id FROM tasks t JOIN dependents d ON t.dependency = d.id)"
    " SELECT " ROOMWISE_TASK_COLUMNS " FROM tasks"
    " WHERE id IN (SELECT id FROM dependents) AND status IN ('Pending', 'Running')"
    " ORDER BY id FOR UPDATE"};
// $3: why (the prerequisite that was canceled).
inline constexpr Statement kCancelDependent{
    "cancel_dependent",
    "UPDATE tasks SET status = 'Canceled', finish_time = $2, updated_at = $2,"
    " lease_expires_at = NULL, last_error = $3,"
    " attempt_token = CASE WHEN status = 'Running' THEN nextval('task_attempt_tokens')"
    "  ELSE attempt_token END"
    " WHERE id = $1 RETURNING " ROOMWISE_TASK_COLUMNS};

inline constexpr Statement kSelectPendingExecute{
    "select_pending_execute", "SELECT " ROOMWISE_TASK_COLUMNS
                              " FROM tasks WHERE type = 'Execute' AND status = 'Pending'"
                              " ORDER BY created_at, id"};
// Only the prerequisites pending tasks name matter to the allocator.
inline constexpr Statement kSelectUnfinishedPrerequisites{
    "select_unfinished_prerequisites",
    "SELECT id FROM tasks WHERE status <> 'RanToCompletion' AND id IN"
    " (SELECT dependency FROM tasks WHERE type = 'Execute' AND status = 'Pending'"
    "  AND dependency IS NOT NULL) ORDER BY id"};
inline constexpr Statement kSelectDoorStates{
    "select_door_states", "SELECT " ROOMWISE_DOOR_STATE_COLUMNS " FROM doors ORDER BY id"};
inline constexpr Statement kSelectStationStates{"select_station_states",
                                                "SELECT " ROOMWISE_STATION_STATE_COLUMNS
                                                " FROM charging_stations ORDER BY id"};

// A claim in one round trip, all or nothing: `locked` takes the row locks of the chain's tasks
// that are still pending (SKIP LOCKED: another claim holding one is a lost race, not a wait);
// only when it got every one of them does the UPDATE start them. The last column is how many
// were locked, so a lost race still says how many were gone; it then returns one row whose task
// columns are NULL. Autocommit: the locks end with the statement.
// One token for the whole chain: the robot gets one TaskGoal and sends one result with it.
// (A bare nextval() in the SET list is evaluated per row, which gave each task its own token.)
// $1 ids, $2 robot, $3 now, $4 lease end.
inline constexpr Statement kClaimExecute{
    "claim_execute",
    "WITH locked AS MATERIALIZED ("
    "  SELECT id FROM tasks WHERE id = ANY($1::bigint[]) AND type = 'Execute'"
    "  AND status = 'Pending' FOR UPDATE SKIP LOCKED),"
    " attempt AS MATERIALIZED (SELECT nextval('task_attempt_tokens') AS token),"
    " started AS ("
    "  UPDATE tasks SET status = 'Running', robot_id = $2, start_time = $3, updated_at = $3,"
    "  lease_expires_at = $4, attempt_token = (SELECT token FROM attempt)"
    "  WHERE id IN (SELECT id FROM locked)"
    "  AND (SELECT count(*) FROM locked) = cardinality($1::bigint[])"
    "  RETURNING " ROOMWISE_TASK_COLUMNS ")"
    " SELECT started.*, (SELECT count(*) FROM locked) FROM (SELECT 1) AS one"
    " LEFT JOIN started ON true"};
/// Column of kClaimExecute's row that holds the number of tasks it locked.
constexpr int kClaimLockedColumn = 22;

inline constexpr Statement kUseDoor{
    "use_door", "UPDATE doors SET is_used = true WHERE id = $1 AND NOT is_used RETURNING x_m, y_m"};
inline constexpr Statement kDoorExists{"door_exists", "SELECT 1 FROM doors WHERE id = $1"};
// The robot stands in front of the door, in the corridor: no target room.
inline constexpr Statement kInsertRunningGather{
    "insert_running_gather",
    "INSERT INTO tasks (type, status, priority, door_id, target_x_m, target_y_m, robot_id,"
    " created_at, updated_at, start_time, lease_expires_at, attempt_token)"
    " VALUES ('GatherEnvironmentInfo', 'Running', 1, $1, $2, $3, $4, $5, $5, $5, $6,"
    " nextval('task_attempt_tokens')) RETURNING " ROOMWISE_TASK_COLUMNS};

inline constexpr Statement kReserveStation{
    "reserve_station",
    "UPDATE charging_stations SET status = 'Reserved', robot_id = $2, updated_at = $3"
    " WHERE id = $1 AND status = 'Free' RETURNING x_m, y_m"};
inline constexpr Statement kStationExists{"station_exists",
                                          "SELECT 1 FROM charging_stations WHERE id = $1"};
inline constexpr Statement kInsertRunningCharging{
    "insert_running_charging",
    "INSERT INTO tasks (type, status, priority, station_id, target_x_m, target_y_m, robot_id,"
    " created_at, updated_at, start_time, lease_expires_at, attempt_token)"
    " VALUES ('Charging', 'Running', 5, $1, $2, $3, $4, $5, $5, $5, $6,"
    " nextval('task_attempt_tokens')) RETURNING " ROOMWISE_TASK_COLUMNS};

inline constexpr Statement kCompleteTask{
    "complete_task",
    "UPDATE tasks SET status = 'RanToCompletion', finish_time = $2, updated_at = $2,"
    " lease_expires_at = NULL WHERE id = $1 RETURNING " ROOMWISE_TASK_COLUMNS};
inline constexpr Statement kRequeueTask{
    "requeue_task",
    "UPDATE tasks SET status = 'Pending', attempts = attempts + 1, last_error = $3,"
    " robot_id = NULL, start_time = NULL, lease_expires_at = NULL, updated_at = $2,"
    // Retry back-off (docs/decisions.md): not offered again for 30 s x 2^attempts, at most 30
    // min, so a robot is not sent straight back to a door it has just found closed. The same
    // rule as services::retry_backoff (the in-memory store); the contract suite checks both.
    " earliest_start = GREATEST(COALESCE(earliest_start, $2::timestamptz),"
    "   $2::timestamptz + make_interval(secs => LEAST(1800, 30 * power(2, attempts))))"
    " WHERE id = $1 RETURNING " ROOMWISE_TASK_COLUMNS};
// $4: 'Error' or 'Canceled'.
inline constexpr Statement kEndTask{
    "end_task",
    "UPDATE tasks SET status = $4, attempts = attempts + 1, last_error = $3, finish_time = $2,"
    " updated_at = $2, lease_expires_at = NULL WHERE id = $1 RETURNING " ROOMWISE_TASK_COLUMNS};
inline constexpr Statement kReleaseDoor{"release_door",
                                        "UPDATE doors SET is_used = false WHERE id = $1"};
// A station the robot only reserved goes back to Free; once charging, the station reports.
inline constexpr Statement kReleaseStation{
    "release_station",
    "UPDATE charging_stations SET status = 'Free', robot_id = NULL, remaining_s = 0,"
    " updated_at = $3 WHERE id = $1 AND robot_id = $2 AND status = 'Reserved'"};

// $2 distance, $3 energy, $4 drive seconds of one attempt, added to the task's sums.
inline constexpr Statement kAddTaskOdometry{
    "add_task_odometry",
    "UPDATE tasks SET distance_m = COALESCE(distance_m, 0) + $2,"
    " energy_pct = COALESCE(energy_pct, 0) + $3, drive_seconds = COALESCE(drive_seconds, 0) + $4"
    " WHERE id = $1"};

inline constexpr Statement kSelectExpired{
    "select_expired_leases", "SELECT " ROOMWISE_TASK_COLUMNS
                             " FROM tasks WHERE status = 'Running'"
                             " AND lease_expires_at < $1 ORDER BY id FOR UPDATE SKIP LOCKED"};
inline constexpr Statement kRenewLease{
    "renew_lease",
    "UPDATE tasks SET lease_expires_at = $2 WHERE robot_id = $1 AND status = 'Running'"};

absl::Status validate(const NewExecuteTask& t) {
    if (!domain::is_finite(t.target)) {
        return absl::InvalidArgumentError("execute task target must be finite, got (" +
                                          std::to_string(t.target.x_m) + ", " +
                                          std::to_string(t.target.y_m) + ")");
    }
    if (t.priority < domain::kMinExecutePriority || t.priority > domain::kMaxExecutePriority) {
        return absl::InvalidArgumentError("execute task priority must be 2..4, got " +
                                          std::to_string(t.priority));
    }
    return absl::OkStatus();
}

/// Checks the prerequisite exists and is an execute task; locks it against deletion.
absl::Status check_dependency(Transaction& tx, domain::TaskId dependency) {
    const auto r = tx.exec(kLockDependency, dependency);
    if (r.empty()) {
        return absl::NotFoundError("dependency task " + std::to_string(dependency) + " not found");
    }
    if (r[0].text(0) != domain::to_string(TaskType::kExecute)) {
        return absl::InvalidArgumentError("dependency task " + std::to_string(dependency) +
                                          " is a " + std::string(r[0].text(0)) +
                                          " task; only execute tasks can be prerequisites");
    }
    return absl::OkStatus();
}

absl::StatusOr<Task> insert_execute(Transaction& tx, const NewExecuteTask& t,
                                    std::optional<domain::TaskId> dependency, Timestamp now) {
    if (auto s = validate(t); !s.ok()) return s;
    if (dependency) {
        if (auto s = check_dependency(tx, *dependency); !s.ok()) return s;
    }
    const auto r = tx.exec(kInsertExecuteTask, t.target.x_m, t.target.y_m, t.target_room,
                           t.priority, dependency, t.description, t.earliest_start, now, t.deadline);
    return detail::task_from_row(r[0]);
}

/// Frees what a gather/charging task held.
void release_target(Transaction& tx, const Task& t, Timestamp now) {
    if (t.type == TaskType::kGatherEnvironmentInfo) {
        tx.exec(kReleaseDoor, static_cast<int>(t.target_id));
    } else if (t.type == TaskType::kCharging && t.robot_id) {
        tx.exec(kReleaseStation, static_cast<int>(t.target_id), *t.robot_id, now);
    }
}

}  // namespace

absl::StatusOr<Task> TaskRepository::create_execute_task(const NewExecuteTask& task,
                                                         Timestamp now) {
    const CountChange counted(changes_);
    return run_transaction(
        pool_, [&](Transaction& tx) { return insert_execute(tx, task, task.dependency, now); });
}

absl::StatusOr<std::vector<Task>> TaskRepository::create_chain(
    std::span<const NewExecuteTask> tasks, Timestamp now) {
    const CountChange counted(changes_);
    if (tasks.empty()) return absl::InvalidArgumentError("a task chain needs at least one task");
    return run_transaction(pool_, [&](Transaction& tx) -> absl::StatusOr<std::vector<Task>> {
        std::vector<Task> out;
        std::optional<domain::TaskId> previous = tasks.front().dependency;
        for (const auto& t : tasks) {
            auto stored = insert_execute(tx, t, previous, now);
            if (!stored.ok()) return stored.status();
            previous = stored->id;
            out.push_back(*std::move(stored));
        }
        return out;
    });
}

absl::StatusOr<Task> TaskRepository::get(domain::TaskId id) {
    auto conn = pool_.acquire();
    const auto r = conn->exec(kSelectTask, id);
    if (r.empty()) return absl::NotFoundError("task " + std::to_string(id) + " not found");
    return detail::task_from_row(r[0]);
}

absl::StatusOr<TaskPage> TaskRepository::list(const TaskFilter& filter, int page_size,
                                              const std::string& page_token) {
    const auto page_rows = services::page_size_of(page_size, kDefaultPageSize, kMaxPageSize);
    if (!page_rows.ok()) return page_rows.status();
    const int size = *page_rows;
    std::optional<Timestamp> after_time;
    std::optional<std::int64_t> after_id;
    if (!page_token.empty()) {
        const auto key = services::decode_task_page_token(page_token);
        if (!key) return absl::InvalidArgumentError("invalid page_token '" + page_token + "'");
        after_time = key->created_at;
        after_id = key->id;
    }
    std::optional<std::string> status, type;
    if (filter.status) status = std::string(domain::to_string(*filter.status));
    if (filter.type) type = std::string(domain::to_string(*filter.type));
    auto conn = pool_.acquire();
    // One row more than the page tells whether another page follows.
    const auto r = conn->exec(kListTasks, status, type, filter.robot_id, filter.created_after,
                              filter.created_before, after_time, after_id, size + 1);
    TaskPage page;
    for (int i = 0; i < std::min(r.size(), size); ++i) {
        page.tasks.push_back(detail::task_from_row(r[i]));
    }
    if (r.size() > size) {
        page.next_page_token =
            services::encode_task_page_token({page.tasks.back().created_at, page.tasks.back().id});
    }
    return page;
}

std::vector<TaskCount> TaskRepository::count_by_status_and_type() {
    auto conn = pool_.acquire();
    const auto r = conn->exec(kCountTasksByStatusAndType);
    std::vector<TaskCount> out;
    for (auto row : r) {
        auto status = domain::task_status_from_string(row.get<std::string>(0));
        auto type = domain::task_type_from_string(row.get<std::string>(1));
        // The CHECK constraints make other values impossible; skip rather than guess.
        if (!status || !type) continue;
        out.push_back({*status, *type, row.get<std::int64_t>(2)});
    }
    return out;
}

std::int64_t TaskRepository::count_deadline_misses(Timestamp now) {
    auto conn = pool_.acquire();
    return conn->exec(kCountDeadlineMisses, now)[0].get<std::int64_t>(0);
}

absl::StatusOr<CancelResult> TaskRepository::cancel(domain::TaskId id, Timestamp now) {
    const CountChange counted(changes_);
    return run_transaction(pool_, [&](Transaction& tx) -> absl::StatusOr<CancelResult> {
        const auto r = tx.exec(kSelectTaskForUpdate, id);
        if (r.empty()) return absl::NotFoundError("task " + std::to_string(id) + " not found");
        const Task before = detail::task_from_row(r[0]);
        if (domain::is_final(before.status)) {
            return absl::FailedPreconditionError("task " + std::to_string(id) + " is already " +
                                                 std::string(domain::to_string(before.status)) +
                                                 " and cannot be canceled");
        }
        CancelResult out{detail::task_from_row(tx.exec(kCancelTask, id, now)[0]), std::nullopt, {}, {}};
        if (before.status == TaskStatus::kRunning) {
            out.notify_robot = before.robot_id;
            out.notify_task_ids.push_back(id);
            release_target(tx, before, now);
        }
        // The rest of its chain can never run in order without it: canceled with it, named.
        const std::string why = "canceled: its prerequisite task " + std::to_string(id) +
                                " was canceled";
        std::vector<Task> dependents;
        for (auto row : tx.exec(kSelectUnfinishedDependents, id)) {
            dependents.push_back(detail::task_from_row(row));
        }
        for (const auto& d : dependents) {
            out.dependents.push_back(detail::task_from_row(tx.exec(kCancelDependent, d.id, now, why)[0]));
            if (d.status == TaskStatus::kRunning && d.robot_id) {
                if (!out.notify_robot) out.notify_robot = d.robot_id;
                if (out.notify_robot == d.robot_id) out.notify_task_ids.push_back(d.id);
            }
        }
        return out;
    });
}

domain::AllocationSnapshot TaskRepository::load_snapshot() {
    auto conn = pool_.acquire();
    Transaction tx(*conn, Isolation::kRepeatableRead, /*read_only=*/true);
    domain::AllocationSnapshot s;
    for (auto row : tx.exec(kSelectPendingExecute))
        s.pending_execute.push_back(detail::task_from_row(row));
    for (auto row : tx.exec(kSelectUnfinishedPrerequisites)) {
        s.unfinished_ids.push_back(row.get<std::int64_t>(0));
    }
    for (auto row : tx.exec(kSelectDoorStates)) s.doors.push_back(detail::door_state_from_row(row));
    for (auto row : tx.exec(kSelectStationStates)) {
        s.stations.push_back(detail::station_state_from_row(row));
    }
    tx.commit();
    return s;
}

absl::StatusOr<std::vector<Task>> TaskRepository::claim_execute(
    const domain::RobotId& robot, std::span<const domain::TaskId> chain, Timestamp now,
    std::chrono::seconds lease) {
    const CountChange counted(changes_);
    if (chain.empty()) return absl::InvalidArgumentError("claim_execute needs at least one task");
    if (robot.empty()) return absl::InvalidArgumentError("claim_execute needs a robot id");
    const std::set<domain::TaskId> distinct(chain.begin(), chain.end());
    if (distinct.size() != chain.size()) {
        return absl::InvalidArgumentError("claim_execute: a task appears twice in the chain");
    }
    const std::vector<domain::TaskId> ids(chain.begin(), chain.end());
    return run_statement(pool_, [&](Connection& conn) -> absl::StatusOr<std::vector<Task>> {
        const auto r = conn.exec(kClaimExecute, ids, robot, now, now + lease);
        const auto locked = r[0].get<std::int64_t>(kClaimLockedColumn);
        if (static_cast<std::size_t>(locked) != ids.size() || r[0].is_null(0)) {
            return absl::AbortedError("lost race: " + std::to_string(ids.size() - locked) +
                                      " of " + std::to_string(ids.size()) +
                                      " tasks are no longer pending or are being claimed");
        }
        std::map<domain::TaskId, Task> by_id;
        for (auto row : r) {
            Task t = detail::task_from_row(row);
            by_id.emplace(t.id, std::move(t));
        }
        std::vector<Task> out;
        for (auto id : ids) out.push_back(std::move(by_id.at(id)));
        return out;
    });
}

absl::StatusOr<Task> TaskRepository::create_and_claim_gather(const domain::RobotId& robot,
                                                             domain::DoorId door, Timestamp now,
                                                             std::chrono::seconds lease) {
    const CountChange counted(changes_);
    if (robot.empty()) return absl::InvalidArgumentError("gather task needs a robot id");
    return run_transaction(pool_, [&](Transaction& tx) -> absl::StatusOr<Task> {
        const auto used = tx.exec(kUseDoor, door);
        if (used.empty()) {
            if (tx.exec(kDoorExists, door).empty()) {
                return absl::NotFoundError("door " + std::to_string(door) + " not found");
            }
            return absl::AbortedError("lost race: door " + std::to_string(door) +
                                      " is already used by another robot");
        }
        const auto r = tx.exec(kInsertRunningGather, door, used[0].get<double>(0),
                               used[0].get<double>(1), robot, now, now + lease);
        return detail::task_from_row(r[0]);
    });
}

absl::StatusOr<Task> TaskRepository::create_and_claim_charging(const domain::RobotId& robot,
                                                               domain::StationId station,
                                                               Timestamp now,
                                                               std::chrono::seconds lease) {
    const CountChange counted(changes_);
    if (robot.empty()) return absl::InvalidArgumentError("charging task needs a robot id");
    return run_transaction(pool_, [&](Transaction& tx) -> absl::StatusOr<Task> {
        const auto reserved = tx.exec(kReserveStation, station, robot, now);
        if (reserved.empty()) {
            if (tx.exec(kStationExists, station).empty()) {
                return absl::NotFoundError("charging station " + std::to_string(station) +
                                           " not found");
            }
            return absl::AbortedError("lost race: charging station " + std::to_string(station) +
                                      " is not free");
        }
        const auto r = tx.exec(kInsertRunningCharging, station, reserved[0].get<double>(0),
                               reserved[0].get<double>(1), robot, now, now + lease);
        return detail::task_from_row(r[0]);
    });
}

absl::StatusOr<Task> TaskRepository::record_result(domain::TaskId id, std::int64_t attempt_token,
                                                   TaskOutcome outcome, const std::string& reason,
                                                   Timestamp now,
                                                   const std::optional<domain::TaskOdometry>& odometry) {
    const CountChange counted(changes_);
    return run_transaction(pool_, [&](Transaction& tx) -> absl::StatusOr<Task> {
        const auto r = tx.exec(kSelectTaskForUpdate, id);
        if (r.empty()) return absl::NotFoundError("task " + std::to_string(id) + " not found");
        const Task before = detail::task_from_row(r[0]);
        if (before.status != TaskStatus::kRunning || before.attempt_token != attempt_token) {
            return absl::FailedPreconditionError(
                "stale result for task " + std::to_string(id) + ": attempt token " +
                std::to_string(attempt_token) + ", current " +
                std::to_string(before.attempt_token) + ", status " +
                std::string(domain::to_string(before.status)));
        }
        if (odometry) {
            tx.exec(kAddTaskOdometry, id, odometry->distance_m, odometry->energy_pct,
                    odometry->drive_s);
        }
        Task after;
        if (outcome == TaskOutcome::kSucceeded) {
            after = detail::task_from_row(tx.exec(kCompleteTask, id, now)[0]);
        } else if (outcome == TaskOutcome::kFailed && before.type == TaskType::kExecute) {
            after = detail::task_from_row(tx.exec(kRequeueTask, id, now, reason)[0]);
        } else {
            const std::string_view status = outcome == TaskOutcome::kCanceled
                                                ? domain::to_string(TaskStatus::kCanceled)
                                                : domain::to_string(TaskStatus::kError);
            after = detail::task_from_row(tx.exec(kEndTask, id, now, reason, status)[0]);
        }
        release_target(tx, before, now);
        return after;
    });
}

absl::StatusOr<long> TaskRepository::requeue_expired_leases(Timestamp now) {
    // Called every second: counted only when it changed something (or may have: it threw).
    CountChange counted(changes_);
    auto result = run_transaction(pool_, [&](Transaction& tx) -> absl::StatusOr<long> {
        long changed = 0;
        for (auto row : tx.exec(kSelectExpired, now)) {
            const Task t = detail::task_from_row(row);
            const std::string reason = "lease expired (robot " + t.robot_id.value_or("?") + ")";
            if (t.type == TaskType::kExecute) {
                tx.exec(kRequeueTask, t.id, now, reason);
            } else {
                tx.exec(kEndTask, t.id, now, reason, domain::to_string(TaskStatus::kError));
                release_target(tx, t, now);
            }
            ++changed;
        }
        return changed;
    });
    if (result.ok() && *result == 0) counted.cancel();
    return result;
}

absl::StatusOr<long> TaskRepository::renew_lease(const domain::RobotId& robot, Timestamp until) {
    return run_transaction(pool_, [&](Transaction& tx) -> absl::StatusOr<long> {
        tx.exec(kAsyncCommit);  // a lost renewal is renewed again within a quarter lease
        return tx.exec(kRenewLease, robot, until).affected();
    });
}

absl::StatusOr<std::vector<domain::Task>> TaskRepository::running_tasks(
    const domain::RobotId& robot) {
    TaskFilter f;
    f.status = TaskStatus::kRunning;
    f.robot_id = robot;
    std::vector<domain::Task> out;
    std::string token;
    do {
        auto page = list(f, kMaxPageSize, token);
        if (!page.ok()) return page.status();
        out.insert(out.end(), page->tasks.begin(), page->tasks.end());
        token = page->next_page_token;
    } while (!token.empty());
    return out;
}

}  // namespace roomwise::db
