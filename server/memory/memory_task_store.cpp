#include "memory/memory_task_store.hpp"

#include <algorithm>
#include <set>
#include <tuple>

#include "services/ports/page_token.hpp"

namespace roomwise::memory {
namespace {

using domain::Task;
using domain::TaskStatus;
using domain::TaskType;
using domain::Timestamp;

/// Counts a write when it goes out of scope (db::TaskRepository counts the same writes).
class CountChange {
public:
    explicit CountChange(std::atomic<std::uint64_t>& n) : n_(n) {}
    ~CountChange() {
        if (!cancelled_) n_.fetch_add(1, std::memory_order_acq_rel);
    }
    CountChange(const CountChange&) = delete;
    CountChange& operator=(const CountChange&) = delete;
    void cancel() { cancelled_ = true; }

private:
    std::atomic<std::uint64_t>& n_;
    bool cancelled_ = false;
};

// The same checks and messages as db::TaskRepository's.
absl::Status validate(const services::NewExecuteTask& t) {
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

}  // namespace

MemoryTaskStore::MemoryTaskStore(const domain::Building& building) {
    for (const auto& r : building.rooms) rooms_.push_back(r.id);
    for (const auto& d : building.doors) doors_[d.id] = domain::DoorState{d, {}, {}, false};
    for (const auto& s : building.stations) {
        domain::StationState st;
        st.station = s;
        stations_[s.id] = st;
    }
}

absl::StatusOr<Task> MemoryTaskStore::insert_execute(const services::NewExecuteTask& t,
                                                     std::optional<domain::TaskId> dependency,
                                                     Timestamp now) {
    if (auto s = validate(t); !s.ok()) return s;
    if (dependency) {
        const auto it = rows_.find(*dependency);
        if (it == rows_.end()) {
            return absl::NotFoundError("dependency task " + std::to_string(*dependency) +
                                       " not found");
        }
        if (it->second.task.type != TaskType::kExecute) {
            return absl::InvalidArgumentError("dependency task " + std::to_string(*dependency) +
                                              " is a " +
                                              std::string(domain::to_string(it->second.task.type)) +
                                              " task; only execute tasks can be prerequisites");
        }
    }
    if (t.target_room && std::find(rooms_.begin(), rooms_.end(), *t.target_room) == rooms_.end()) {
        // What the positions.room_id foreign key says (23503 -> FAILED_PRECONDITION).
        return absl::FailedPreconditionError("room " + std::to_string(*t.target_room) +
                                             " not found");
    }
    Task task;
    task.id = next_task_id_++;
    task.type = TaskType::kExecute;
    task.status = TaskStatus::kPending;
    task.priority = t.priority;
    task.target_id = next_custom_point_id_++;
    task.target = t.target;
    task.target_room = t.target_room;
    task.dependency = dependency;
    task.description = t.description;
    task.created_at = now;
    task.earliest_start = t.earliest_start;
    task.deadline = t.deadline;
    Row& row = rows_[task.id];
    row = Row{task, std::nullopt};
    track(row);
    return task;
}

absl::StatusOr<Task> MemoryTaskStore::create_execute_task(const services::NewExecuteTask& task,
                                                          Timestamp now) {
    const CountChange counted(changes_);
    std::lock_guard lock(mu_);
    return insert_execute(task, task.dependency, now);
}

absl::StatusOr<std::vector<Task>> MemoryTaskStore::create_chain(
    std::span<const services::NewExecuteTask> tasks, Timestamp now) {
    const CountChange counted(changes_);
    if (tasks.empty()) return absl::InvalidArgumentError("a task chain needs at least one task");
    std::lock_guard lock(mu_);
    // All or nothing: undo the inserts (and the id sequences, which PostgreSQL would not
    // roll back; nobody relies on ids being dense) when one fails.
    std::vector<Task> out;
    std::optional<domain::TaskId> previous = tasks.front().dependency;
    for (const auto& t : tasks) {
        auto stored = insert_execute(t, previous, now);
        if (!stored.ok()) {
            for (const auto& done : out) {
                live_.erase(done.id);
                rows_.erase(done.id);
            }
            return stored.status();
        }
        previous = stored->id;
        out.push_back(*std::move(stored));
    }
    return out;
}

absl::StatusOr<Task> MemoryTaskStore::get(domain::TaskId id) {
    std::lock_guard lock(mu_);
    const auto it = rows_.find(id);
    if (it == rows_.end()) return absl::NotFoundError("task " + std::to_string(id) + " not found");
    return it->second.task;
}

absl::StatusOr<std::vector<Task>> MemoryTaskStore::running_tasks(const domain::RobotId& robot) {
    std::vector<Task> out;
    {
        std::lock_guard lock(mu_);
        for (const auto& [id, row] : live_) {
            if (row->task.status == TaskStatus::kRunning && row->task.robot_id == robot) {
                out.push_back(row->task);
            }
        }
    }
    std::sort(out.begin(), out.end(), [](const Task& a, const Task& b) {
        return std::tie(a.created_at, a.id) < std::tie(b.created_at, b.id);
    });
    return out;
}

absl::StatusOr<services::TaskPage> MemoryTaskStore::list(const services::TaskFilter& filter,
                                                         int page_size,
                                                         const std::string& page_token) {
    const auto page_rows = services::page_size_of(page_size, kDefaultPageSize, kMaxPageSize);
    if (!page_rows.ok()) return page_rows.status();
    const auto size = static_cast<std::size_t>(*page_rows);
    std::optional<services::TaskPageKey> after;
    if (!page_token.empty()) {
        after = services::decode_task_page_token(page_token);
        if (!after) return absl::InvalidArgumentError("invalid page_token '" + page_token + "'");
    }
    // Ordered and compared at the token's (and the database's) microsecond resolution, so the
    // task a token names is never shown again.
    const auto key = [](const Task& t) {
        return std::tuple(std::chrono::floor<std::chrono::microseconds>(t.created_at), t.id);
    };
    std::vector<Task> matches;
    {
        std::lock_guard lock(mu_);
        for (const auto& [id, row] : rows_) {
            const Task& t = row.task;
            if ((filter.status && t.status != *filter.status) ||
                (filter.type && t.type != *filter.type) ||
                (filter.robot_id && t.robot_id != filter.robot_id) ||
                (filter.created_after && t.created_at < *filter.created_after) ||
                (filter.created_before && t.created_at >= *filter.created_before) ||
                (after && key(t) <= std::tuple(std::chrono::floor<std::chrono::microseconds>(
                                                   after->created_at),
                                               after->id))) {
                continue;
            }
            matches.push_back(t);
        }
    }
    std::sort(matches.begin(), matches.end(),
              [&](const Task& a, const Task& b) { return key(a) < key(b); });
    services::TaskPage page;
    if (matches.size() > size) {
        matches.resize(size);
        page.next_page_token =
            services::encode_task_page_token({matches.back().created_at, matches.back().id});
    }
    page.tasks = std::move(matches);
    return page;
}

absl::StatusOr<services::CancelResult> MemoryTaskStore::cancel(domain::TaskId id, Timestamp now) {
    const CountChange counted(changes_);
    std::lock_guard lock(mu_);
    const auto it = rows_.find(id);
    if (it == rows_.end()) return absl::NotFoundError("task " + std::to_string(id) + " not found");
    Row& row = it->second;
    const Task before = row.task;
    if (domain::is_final(before.status)) {
        return absl::FailedPreconditionError("task " + std::to_string(id) + " is already " +
                                             std::string(domain::to_string(before.status)) +
                                             " and cannot be canceled");
    }
    row.task.status = TaskStatus::kCanceled;
    row.task.finish_time = now;
    row.lease_expires_at.reset();
    track(row);
    // A canceled running task gets a new attempt token so the robot's late result is stale.
    if (before.status == TaskStatus::kRunning) row.task.attempt_token = next_attempt_token_++;
    services::CancelResult out{row.task, std::nullopt, {}, {}};
    if (before.status == TaskStatus::kRunning) {
        out.notify_robot = before.robot_id;
        out.notify_task_ids.push_back(id);
        release_target(before);
    }
    // The rest of its chain can never run in order without it: canceled with it, named.
    // Dependents are followed through tasks of any status, as the SQL's recursive query does.
    std::set<domain::TaskId> dependents;
    std::vector<domain::TaskId> frontier{id};
    while (!frontier.empty()) {
        const auto prerequisite = frontier.back();
        frontier.pop_back();
        for (const auto& [other_id, other] : rows_) {
            if (other.task.dependency == prerequisite && dependents.insert(other_id).second) {
                frontier.push_back(other_id);
            }
        }
    }
    const std::string why =
        "canceled: its prerequisite task " + std::to_string(id) + " was canceled";
    for (auto dependent_id : dependents) {  // in id order
        Row& d = rows_.at(dependent_id);
        const Task was = d.task;
        if (was.status != TaskStatus::kPending && was.status != TaskStatus::kRunning) continue;
        d.task.status = TaskStatus::kCanceled;
        d.task.finish_time = now;
        d.task.last_error = why;
        d.lease_expires_at.reset();
        track(d);
        if (was.status == TaskStatus::kRunning) d.task.attempt_token = next_attempt_token_++;
        out.dependents.push_back(d.task);
        if (was.status == TaskStatus::kRunning && was.robot_id) {
            if (!out.notify_robot) out.notify_robot = was.robot_id;
            if (out.notify_robot == was.robot_id) out.notify_task_ids.push_back(dependent_id);
        }
    }
    return out;
}

domain::AllocationSnapshot MemoryTaskStore::load_snapshot() {
    std::lock_guard lock(mu_);
    domain::AllocationSnapshot s;
    std::set<domain::TaskId> named;
    // Sorted by reference and copied once (ids are unique, so the order is the same as sorting
    // the copies): a what-if backlog of a thousand tasks is a thousand copies per request.
    std::vector<const Task*> pending;
    for (const auto& [id, row] : live_) {
        const auto& t = row->task;
        if (t.type != TaskType::kExecute || t.status != TaskStatus::kPending) continue;
        pending.push_back(&t);
        if (t.dependency) named.insert(*t.dependency);
    }
    std::sort(pending.begin(), pending.end(), [](const Task* a, const Task* b) {
        return a->created_at != b->created_at ? a->created_at < b->created_at : a->id < b->id;
    });
    s.pending_execute.reserve(pending.size());
    for (const Task* t : pending) s.pending_execute.push_back(*t);
    for (auto id : named) {
        const auto it = rows_.find(id);
        if (it != rows_.end() && it->second.task.status != TaskStatus::kRanToCompletion) {
            s.unfinished_ids.push_back(id);
        }
    }
    for (const auto& [id, d] : doors_) s.doors.push_back(d);
    for (const auto& [id, st] : stations_) s.stations.push_back(st);
    return s;
}

absl::StatusOr<std::vector<Task>> MemoryTaskStore::claim_execute(
    const domain::RobotId& robot, std::span<const domain::TaskId> chain, Timestamp now,
    std::chrono::seconds lease) {
    const CountChange counted(changes_);
    if (chain.empty()) return absl::InvalidArgumentError("claim_execute needs at least one task");
    if (robot.empty()) return absl::InvalidArgumentError("claim_execute needs a robot id");
    const std::set<domain::TaskId> distinct(chain.begin(), chain.end());
    if (distinct.size() != chain.size()) {
        return absl::InvalidArgumentError("claim_execute: a task appears twice in the chain");
    }
    std::lock_guard lock(mu_);
    std::size_t pending = 0;
    for (auto id : chain) {
        const auto it = rows_.find(id);
        if (it != rows_.end() && it->second.task.type == TaskType::kExecute &&
            it->second.task.status == TaskStatus::kPending) {
            ++pending;
        }
    }
    if (pending != chain.size()) {
        return absl::AbortedError("lost race: " + std::to_string(chain.size() - pending) + " of " +
                                  std::to_string(chain.size()) +
                                  " tasks are no longer pending or are being claimed");
    }
    // One token for the whole chain: the robot gets one TaskGoal and sends one result with it.
    const auto token = next_attempt_token_++;
    std::vector<Task> out;
    for (auto id : chain) {
        Row& row = rows_.at(id);
        row.task.status = TaskStatus::kRunning;
        row.task.robot_id = robot;
        row.task.start_time = now;
        row.task.attempt_token = token;
        row.lease_expires_at = now + lease;
        track(row);
        out.push_back(row.task);
    }
    return out;
}

Task& MemoryTaskStore::insert_running(TaskType type, int priority, domain::TargetId target,
                                      domain::Point2 position, const domain::RobotId& robot,
                                      Timestamp now, std::chrono::seconds lease) {
    Task t;
    t.id = next_task_id_++;
    t.type = type;
    t.status = TaskStatus::kRunning;
    t.priority = priority;
    t.target_id = target;
    t.target = position;
    t.robot_id = robot;
    t.created_at = now;
    t.start_time = now;
    t.attempt_token = next_attempt_token_++;
    auto& row = rows_[t.id];
    row = Row{t, now + lease};
    track(row);
    return row.task;
}

absl::StatusOr<Task> MemoryTaskStore::create_and_claim_gather(const domain::RobotId& robot,
                                                              domain::DoorId door, Timestamp now,
                                                              std::chrono::seconds lease) {
    const CountChange counted(changes_);
    if (robot.empty()) return absl::InvalidArgumentError("gather task needs a robot id");
    std::lock_guard lock(mu_);
    const auto it = doors_.find(door);
    if (it == doors_.end()) {
        return absl::NotFoundError("door " + std::to_string(door) + " not found");
    }
    if (it->second.is_used) {
        return absl::AbortedError("lost race: door " + std::to_string(door) +
                                  " is already used by another robot");
    }
    it->second.is_used = true;
    // The robot stands in front of the door, in the corridor: no target room.
    return insert_running(TaskType::kGatherEnvironmentInfo, domain::kGatherPriority, door,
                          it->second.door.position, robot, now, lease);
}

absl::StatusOr<Task> MemoryTaskStore::create_and_claim_charging(const domain::RobotId& robot,
                                                                domain::StationId station,
                                                                Timestamp now,
                                                                std::chrono::seconds lease) {
    const CountChange counted(changes_);
    if (robot.empty()) return absl::InvalidArgumentError("charging task needs a robot id");
    std::lock_guard lock(mu_);
    const auto it = stations_.find(station);
    if (it == stations_.end()) {
        return absl::NotFoundError("charging station " + std::to_string(station) + " not found");
    }
    if (it->second.status != domain::StationStatus::kFree) {
        return absl::AbortedError("lost race: charging station " + std::to_string(station) +
                                  " is not free");
    }
    it->second.status = domain::StationStatus::kReserved;
    it->second.robot_id = robot;
    return insert_running(TaskType::kCharging, domain::kChargingPriority, station,
                          it->second.station.position, robot, now, lease);
}

void MemoryTaskStore::requeue(Row& row, Timestamp now, const std::string& reason) {
    auto& t = row.task;
    const Timestamp retry_at = now + services::retry_backoff(t.attempts);
    t.earliest_start = std::max(t.earliest_start.value_or(now), retry_at);
    t.status = TaskStatus::kPending;
    t.attempts += 1;
    t.last_error = reason;
    t.robot_id.reset();
    t.start_time.reset();
    row.lease_expires_at.reset();
    track(row);
}

void MemoryTaskStore::end(Row& row, TaskStatus status, Timestamp now, const std::string& reason) {
    row.task.status = status;
    row.task.attempts += 1;
    row.task.last_error = reason;
    row.task.finish_time = now;
    row.lease_expires_at.reset();
    track(row);
}

void MemoryTaskStore::track(Row& row) {
    if (domain::is_final(row.task.status)) {
        live_.erase(row.task.id);
    } else {
        live_[row.task.id] = &row;
    }
}

void MemoryTaskStore::release_target(const Task& t) {
    if (t.type == TaskType::kGatherEnvironmentInfo) {
        if (auto it = doors_.find(static_cast<domain::DoorId>(t.target_id)); it != doors_.end()) {
            it->second.is_used = false;
        }
    } else if (t.type == TaskType::kCharging && t.robot_id) {
        // A station the robot only reserved goes back to Free; once charging, the station
        // reports.
        auto it = stations_.find(static_cast<domain::StationId>(t.target_id));
        if (it != stations_.end() && it->second.robot_id == t.robot_id &&
            it->second.status == domain::StationStatus::kReserved) {
            it->second.status = domain::StationStatus::kFree;
            it->second.robot_id.reset();
            it->second.remaining = domain::Seconds{0.0};
        }
    }
}

absl::StatusOr<Task> MemoryTaskStore::record_result(
    domain::TaskId id, std::int64_t attempt_token, services::TaskOutcome outcome,
    const std::string& reason, Timestamp now, const std::optional<domain::TaskOdometry>& odometry) {
    const CountChange counted(changes_);
    std::lock_guard lock(mu_);
    const auto it = rows_.find(id);
    if (it == rows_.end()) return absl::NotFoundError("task " + std::to_string(id) + " not found");
    Row& row = it->second;
    const Task before = row.task;
    if (before.status != TaskStatus::kRunning || before.attempt_token != attempt_token) {
        return absl::FailedPreconditionError(
            "stale result for task " + std::to_string(id) + ": attempt token " +
            std::to_string(attempt_token) + ", current " + std::to_string(before.attempt_token) +
            ", status " + std::string(domain::to_string(before.status)));
    }
    if (odometry) {
        auto sum = row.task.odometry.value_or(domain::TaskOdometry{});
        sum.distance_m += odometry->distance_m;
        sum.energy_pct += odometry->energy_pct;
        sum.drive_s += odometry->drive_s;
        row.task.odometry = sum;
    }
    if (outcome == services::TaskOutcome::kSucceeded) {
        row.task.status = TaskStatus::kRanToCompletion;
        row.task.finish_time = now;
        row.lease_expires_at.reset();
        track(row);
    } else if (outcome == services::TaskOutcome::kFailed && before.type == TaskType::kExecute) {
        requeue(row, now, reason);
    } else {
        end(row,
            outcome == services::TaskOutcome::kCanceled ? TaskStatus::kCanceled
                                                        : TaskStatus::kError,
            now, reason);
    }
    release_target(before);
    return row.task;
}

absl::StatusOr<long> MemoryTaskStore::requeue_expired_leases(Timestamp now) {
    CountChange counted(changes_);
    std::lock_guard lock(mu_);
    long changed = 0;
    // requeue/end may drop the row from live_: step past it first.
    for (auto it = live_.begin(); it != live_.end();) {
        Row& row = *it->second;
        ++it;
        if (row.task.status != TaskStatus::kRunning || !row.lease_expires_at ||
            !(*row.lease_expires_at < now)) {
            continue;
        }
        const Task before = row.task;
        const std::string reason = "lease expired (robot " + before.robot_id.value_or("?") + ")";
        if (before.type == TaskType::kExecute) {
            requeue(row, now, reason);
        } else {
            end(row, TaskStatus::kError, now, reason);
            release_target(before);
        }
        ++changed;
    }
    if (changed == 0) counted.cancel();
    return changed;
}

absl::StatusOr<long> MemoryTaskStore::renew_lease(const domain::RobotId& robot, Timestamp until) {
    std::lock_guard lock(mu_);
    long n = 0;
    for (auto& [id, row] : live_) {
        if (row->task.status == TaskStatus::kRunning && row->task.robot_id == robot) {
            row->lease_expires_at = until;
            ++n;
        }
    }
    return n;
}

std::optional<Timestamp> MemoryTaskStore::lease_expires_at(domain::TaskId id) const {
    std::lock_guard lock(mu_);
    const auto it = rows_.find(id);
    if (it == rows_.end()) return std::nullopt;
    return it->second.lease_expires_at;
}

bool MemoryTaskStore::update_door_status(domain::DoorId door, bool open,
                                         Timestamp measured_at) {
    std::lock_guard lock(mu_);
    const auto it = doors_.find(door);
    if (it == doors_.end()) return false;
    auto& d = it->second;
    if (!d.last_update || *d.last_update <= measured_at) {
        d.open = open;
        d.last_update = measured_at;
    }
    return true;
}

std::optional<domain::DoorState> MemoryTaskStore::door_state(domain::DoorId door) const {
    std::lock_guard lock(mu_);
    const auto it = doors_.find(door);
    if (it == doors_.end()) return std::nullopt;
    return it->second;
}

std::vector<domain::DoorState> MemoryTaskStore::doors() const {
    std::lock_guard lock(mu_);
    std::vector<domain::DoorState> out;
    out.reserve(doors_.size());
    for (const auto& [id, d] : doors_) out.push_back(d);
    return out;
}

std::vector<domain::StationState> MemoryTaskStore::stations() const {
    std::lock_guard lock(mu_);
    std::vector<domain::StationState> out;
    out.reserve(stations_.size());
    for (const auto& [id, s] : stations_) out.push_back(s);
    return out;
}

absl::Status MemoryTaskStore::update_station_state(domain::StationId station,
                                                   domain::StationStatus status,
                                                   const std::optional<domain::RobotId>& robot,
                                                   double battery_level_pct,
                                                   domain::Seconds remaining) {
    std::lock_guard lock(mu_);
    const auto it = stations_.find(station);
    if (it == stations_.end()) {
        return absl::NotFoundError("charging station " + std::to_string(station) + " not found");
    }
    // The charging_stations table's CHECK constraints (23514 -> INVALID_ARGUMENT).
    if ((status == domain::StationStatus::kFree) != !robot.has_value()) {
        return absl::InvalidArgumentError(
            "charging station " + std::to_string(station) + ": status " +
            std::string(domain::to_string(status)) +
            (robot ? " with robot '" + *robot + "'" : std::string(" without a robot")) +
            " (a station has a robot exactly when it is not Free)");
    }
    if (!(battery_level_pct >= 0.0 && battery_level_pct <= 100.0)) {
        return absl::InvalidArgumentError("charging station " + std::to_string(station) +
                                          ": battery level must be 0..100 percent, got " +
                                          std::to_string(battery_level_pct));
    }
    if (!(remaining.count() >= 0.0)) {
        return absl::InvalidArgumentError("charging station " + std::to_string(station) +
                                          ": remaining time must be >= 0 s, got " +
                                          std::to_string(remaining.count()));
    }
    auto& st = it->second;
    st.status = status;
    st.robot_id = robot;
    st.battery_level_pct = battery_level_pct;
    st.remaining = remaining;
    return absl::OkStatus();
}

std::vector<Task> MemoryTaskStore::all_tasks() const {
    std::lock_guard lock(mu_);
    std::vector<Task> out;
    out.reserve(rows_.size());
    for (const auto& [id, row] : rows_) out.push_back(row.task);
    return out;
}

}  // namespace roomwise::memory
