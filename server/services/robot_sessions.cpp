#include "services/robot_sessions.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "absl/strings/str_cat.h"

namespace roomwise::services {
namespace {

domain::Duration seconds(double s) {
    return std::chrono::duration_cast<domain::Duration>(std::chrono::duration<double>(s));
}

/// Whether `robot` may report a result for task `id`: NOT_FOUND for no such task,
/// PERMISSION_DENIED when another robot holds it (attempt tokens are sequence numbers, so a
/// token alone proves nothing). The attempt token itself is the store's check.
absl::Status check_result_owner(TaskStore& tasks, domain::TaskId id, const domain::RobotId& robot) {
    auto task = tasks.get(id);
    if (!task.ok()) return task.status();
    if (task->robot_id != robot) {
        return absl::PermissionDeniedError(absl::StrCat("task ", id, " is held by robot '",
                                                        task->robot_id.value_or(""), "', not '",
                                                        robot, "'"));
    }
    return absl::OkStatus();
}

}  // namespace

TaskEnding ending_of(const RobotResult& result, std::size_t index) {
    return chain_task_outcome(result.succeeded, result.description, result.goals_reached,
                              static_cast<int>(index));
}

TaskAnswer no_task_after(const absl::Status& error) {
    return {std::nullopt, std::string(error.message()), absl::IsUnavailable(error) ? 2.0 : 5.0};
}

double effective_lease_seconds(double configured_s, const domain::Clock& clock) {
    const double shortest_s = clock.simulated_of_wall(domain::Seconds(kMinLeaseWallS)).count();
    return clock.speed() > 1.0 ? std::max(configured_s, shortest_s) : configured_s;
}

RobotSessions::RobotSessions(Dispatcher& dispatcher, TaskStore& tasks, FleetEvents& events,
                             const domain::Clock& clock, Options options)
    : dispatcher_(dispatcher), tasks_(tasks), events_(events), clock_(clock), options_(options) {}

std::vector<domain::TaskId> RobotSessions::hello(RobotSession& s,
                                                 const std::set<domain::TaskId>& robot_holds) {
    std::vector<domain::TaskId> kept;
    std::vector<domain::Task> release;
    if (auto running = tasks_.running_tasks(s.robot_id); running.ok()) {
        for (const auto& t : *running) {
            if (robot_holds.contains(t.id)) {
                kept.push_back(t.id);
            } else {
                release.push_back(t);
            }
        }
    }
    const std::string reason = "robot reconnected without the task";
    for (const auto& t : release) {
        auto r = tasks_.record_result(t.id, t.attempt_token, TaskOutcome::kFailed, reason,
                                      clock_.now());
        if (r.ok()) spdlog::info("robot {}: task {} released ({})", s.robot_id, t.id, reason);
    }
    return kept;
}

void RobotSessions::welcomed(RobotSession& s) {
    renew(s, /*force=*/true);
    record_presence(s, true, std::nullopt, /*force=*/true);
}

absl::StatusOr<TaskAnswer> RobotSessions::request_task(RobotSession& s, double battery_pct,
                                                       domain::Pose2 pose) {
    s.battery_pct = battery_pct;
    s.pose = pose;
    retry_unrecorded_results(s, true);  // the robot no longer holds those tasks
    auto a = dispatcher_.request_task(domain::TaskRequest{s.robot_id, battery_pct, pose});
    if (!a.ok()) return a.status();
    TaskAnswer answer;
    if (a->kind == allocator::DecisionKind::kIdle) {
        answer.reason = a->explanation;
        const auto floor =
            clock_.simulated_of_wall(domain::Seconds(options_.idle_retry_floor_wall_s));
        answer.retry_after_s = std::max(static_cast<double>(a->retry_after.count()), floor.count());
        return answer;
    }
    s.current_task = a->tasks.empty() ? std::nullopt : std::optional(a->tasks.front().id);
    answer.assignment = std::move(*a);
    return answer;
}

void RobotSessions::observed(RobotSession& s, std::optional<double> battery_pct,
                             std::optional<domain::Pose2> pose) {
    if (battery_pct) s.battery_pct = *battery_pct;
    if (pose) s.pose = *pose;
}

void RobotSessions::renew(RobotSession& s, bool force) {
    if (!force && !s.current_task) return;  // nothing held, nothing to renew
    const auto now = clock_.now();
    // A quarter of the lease in simulated time is a quarter of its wall length at any speed.
    if (!force && s.last_renew && now - *s.last_renew < seconds(options_.lease_seconds / 4.0)) {
        return;
    }
    (void)tasks_.renew_lease(s.robot_id, now + seconds(options_.lease_seconds));
    s.last_renew = now;
}

void RobotSessions::result(RobotSession& s, RobotResult result) {
    // The robot forgets a result once the server acks it, even with ok = false, so a result
    // that cannot be stored now (store away) is kept here and applied again later. Without
    // this its task stayed Running for ever, the lease renewed by the robot's own state
    // messages while the robot did other work (tests/integration/faults/db_outage.sh).
    // A robot resends a result the server could not store (ack ok = false); keep it once.
    const bool kept = std::any_of(
        s.unrecorded_results.begin(), s.unrecorded_results.end(),
        [&](const RobotResult& r) { return r.attempt_token == result.attempt_token; });
    if (!kept) {
        if (s.unrecorded_results.size() >= kMaxUnrecordedResults) {
            s.unrecorded_results.pop_front();  // the lease releases that task in the end
        }
        s.unrecorded_results.push_back(std::move(result));
    }
    retry_unrecorded_results(s, false);
    s.current_task.reset();
    record_presence(s, true, std::nullopt);
}

void RobotSessions::state(RobotSession& s, std::optional<domain::TaskId> current_task) {
    if (current_task) s.current_task = current_task;
    renew(s);
    retry_unrecorded_results(s, true);
    record_presence(s, true, current_task);
}

absl::Status RobotSessions::factsheet(const RobotSession& s, domain::RobotFactsheet factsheet) {
    auto st = events_.robot_factsheet(s.robot_id, std::move(factsheet));
    if (st.ok()) spdlog::info("robot {}: factsheet stored", s.robot_id);
    return st;
}

void RobotSessions::disconnected(RobotSession& s) {
    try {
        record_presence(s, false, s.current_task, /*force=*/true);
    } catch (...) {
        // The store may be the reason the stream ended; the lease covers the rest.
    }
}

void RobotSessions::retry_unrecorded_results(RobotSession& s, bool late) {
    while (!s.unrecorded_results.empty()) {
        const auto& r = s.unrecorded_results.front();
        apply_result(s, r);  // throws while the store is away
        if (late) {
            spdlog::info("robot {}: result for task {} (token {}) stored on a retry", s.robot_id,
                         r.task_ids.empty() ? 0 : r.task_ids.front(), r.attempt_token);
        }
        s.unrecorded_results.pop_front();
    }
}

void RobotSessions::apply_result(RobotSession& s, const RobotResult& result) {
    const auto now = clock_.now();
    for (std::size_t i = 0; i < result.task_ids.size(); ++i) {
        const auto id = result.task_ids[i];
        if (auto owner = check_result_owner(tasks_, id, s.robot_id); !owner.ok()) {
            spdlog::warn("robot {}: result for task {} ignored: {}", s.robot_id, id,
                         std::string(owner.message()));
            continue;
        }
        const auto ending = ending_of(result, i);
        const auto odometry = i < result.odometry.size() ? result.odometry[i] : std::nullopt;
        auto r = tasks_.record_result(id, result.attempt_token, ending.outcome, ending.reason, now,
                                      odometry);
        if (!r.ok()) {
            spdlog::info("robot {}: result for task {} not applied: {}", s.robot_id, id,
                         std::string(r.status().message()));
        }
    }
}

void RobotSessions::record_presence(RobotSession& s, bool connected,
                                    std::optional<domain::TaskId> task, bool force) {
    if (force || !connected) {
        (void)events_.robot_seen(s.robot_id, s.battery_pct, s.pose, connected, task);
    } else {
        events_.robot_heartbeat(s.robot_id, s.battery_pct, s.pose);  // batched, ~1 s
    }
}

}  // namespace roomwise::services
