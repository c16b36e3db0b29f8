#include "services/task_submission.hpp"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/time.h"

namespace roomwise::services {

TaskSubmission::TaskSubmission(TaskStore& tasks, const world::World& world,
                               const PathPlanner& planner, const domain::Clock& clock)
    : tasks_(tasks), world_(world), planner_(planner), clock_(clock) {
    // Stations stand in the corridor, which connects every room: reachability from the first
    // one is reachability for the fleet. A building without stations falls back to door 1.
    if (!world_.building.stations.empty()) {
        reference_ = world_.building.stations.front().position;
    } else if (!world_.building.doors.empty()) {
        reference_ = world_.building.doors.front().position;
    }
}

absl::Status TaskSubmission::validate_point(domain::Point2 p, const std::string& field) const {
    if (!domain::is_finite(p)) {
        return absl::InvalidArgumentError(
            absl::StrCat(field, " must be finite, got (", p.x_m, ", ", p.y_m, ")"));
    }
    if (auto st = world_.validate_target(p); !st.ok()) {
        return absl::InvalidArgumentError(absl::StrCat(field, ": ", st.message()));
    }
    if (auto st = planner_.check_reachable(reference_, p); !st.ok()) {
        return absl::InvalidArgumentError(absl::StrCat(field, ": ", st.message()));
    }
    return absl::OkStatus();
}

absl::Status TaskSubmission::validate_common(int priority, const std::string& description) const {
    if (priority < domain::kMinExecutePriority || priority > domain::kMaxExecutePriority) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "priority must be between %d and %d for an execute task, got %d",
            domain::kMinExecutePriority, domain::kMaxExecutePriority, priority));
    }
    if (description.size() > kMaxDescriptionBytes) {
        return absl::InvalidArgumentError(absl::StrCat("description is ", description.size(),
                                                       " bytes; at most ", kMaxDescriptionBytes,
                                                       " are allowed"));
    }
    // PostgreSQL text cannot hold NUL; its client library would store only the part before it.
    if (auto nul = description.find('\0'); nul != std::string::npos) {
        return absl::InvalidArgumentError(
            absl::StrCat("description must not contain NUL bytes, found one at offset ", nul));
    }
    return absl::OkStatus();
}

namespace {

std::string utc(domain::Timestamp t) {
    return absl::FormatTime("%Y-%m-%dT%H:%M:%E*SZ", absl::FromChrono(t), absl::UTCTimeZone());
}

}  // namespace

absl::Status TaskSubmission::validate_deadline(std::optional<domain::Timestamp> deadline,
                                               std::optional<domain::Timestamp> earliest_start,
                                               domain::Timestamp now) const {
    if (!deadline) return absl::OkStatus();
    if (*deadline < now) {
        return absl::InvalidArgumentError(absl::StrCat("deadline ", utc(*deadline),
                                                       " is in the past (now ", utc(now), ")"));
    }
    if (earliest_start && *deadline < *earliest_start) {
        return absl::InvalidArgumentError(absl::StrCat("deadline ", utc(*deadline),
                                                       " is before earliest_start ",
                                                       utc(*earliest_start)));
    }
    return absl::OkStatus();
}

absl::StatusOr<domain::Task> TaskSubmission::submit(const ExecuteRequest& r) {
    if (auto st = validate_common(r.priority, r.description); !st.ok()) return st;
    const auto now = clock_.now();
    if (auto st = validate_deadline(r.deadline, r.earliest_start, now); !st.ok()) return st;
    if (auto st = validate_point(r.target, "target"); !st.ok()) return st;
    NewExecuteTask t;
    t.target = r.target;
    t.target_room = world_.building.room_at(r.target);
    t.priority = r.priority;
    t.earliest_start = r.earliest_start;
    t.dependency = r.dependency;
    t.description = r.description;
    t.deadline = r.deadline;
    return tasks_.create_execute_task(t, now);
}

absl::StatusOr<std::vector<domain::Task>> TaskSubmission::submit_chain(
    std::span<const domain::Point2> points, int priority,
    std::optional<domain::Timestamp> earliest_start, const std::string& description,
    std::optional<domain::Timestamp> deadline) {
    if (points.empty()) return absl::InvalidArgumentError("points must hold at least one point");
    if (points.size() > kMaxChainLength) {
        return absl::InvalidArgumentError(absl::StrCat("a chain holds at most ", kMaxChainLength,
                                                       " points, got ", points.size()));
    }
    if (auto st = validate_common(priority, description); !st.ok()) return st;
    const auto now = clock_.now();
    if (auto st = validate_deadline(deadline, earliest_start, now); !st.ok()) return st;
    std::vector<NewExecuteTask> tasks;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (auto st = validate_point(points[i], absl::StrCat("points[", i, "]")); !st.ok()) return st;
        NewExecuteTask t;
        t.target = points[i];
        t.target_room = world_.building.room_at(points[i]);
        t.priority = priority;
        t.earliest_start = earliest_start;
        t.description = description;
        t.deadline = deadline;
        tasks.push_back(std::move(t));
    }
    return tasks_.create_chain(tasks, now);
}

}  // namespace roomwise::services
