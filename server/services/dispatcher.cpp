#include "services/dispatcher.hpp"

#include <spdlog/spdlog.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "db/errors.hpp"

namespace roomwise::services {

Dispatcher::Dispatcher(db::TaskRepository& tasks, const allocator::Allocator& allocator,
                       const planner::Planner& planner, const domain::Building& building,
                       const domain::Clock& clock, CostModelSource model, Options options)
    : tasks_(tasks), allocator_(allocator), planner_(planner), building_(building), clock_(clock),
      model_(std::move(model)), options_(options), reservations_(options.reservation_hold) {}

std::string explain(const allocator::Offer& o) {
    return absl::StrFormat(
        "cost %.3f = battery %.3f + waiting %.3f + possibility %.3f + priority %.3f + time %.3f + "
        "is_used %.3f (B=%.2f%% over %d goal(s), p=%.3f, travel %.0fs)",
        o.cost, o.terms.battery, o.terms.waiting, o.terms.possibility, o.terms.priority,
        o.terms.time, o.terms.is_used, o.inputs.battery_pct, o.inputs.goals, o.inputs.possibility,
        o.inputs.travel_s);
}

absl::StatusOr<Assignment> Dispatcher::request_task(const domain::TaskRequest& request) {
    const auto model = model_();
    allocator::AllocateOptions excluded;
    for (int round = 0; round < options_.max_decisions; ++round) {
        const auto now = clock_.now();
        const auto snapshot_loaded = domain::steady_now();
        const auto snapshot = tasks_.load_snapshot();
        allocator::Decision decision;
        {
            std::lock_guard lock(decide_mu_);
            allocator::AllocateOptions options = excluded;
            reservations_.exclude_reserved(options, snapshot_loaded, domain::steady_now());
            decision = allocator_.decide(now, request, snapshot, model, options);
            const auto reserved_at = domain::steady_now();
            if (decision.offer) reservations_.reserve(*decision.offer, reserved_at);
            for (const auto& alt : decision.alternatives) reservations_.reserve(alt, reserved_at);
        }
        if (decision.kind == allocator::DecisionKind::kIdle || !decision.offer) {
            Assignment idle;
            idle.kind = allocator::DecisionKind::kIdle;
            idle.explanation = decision.reason;
            idle.retry_after = decision.retry_after;
            return idle;
        }
        std::vector<const allocator::Offer*> offers{&*decision.offer};
        for (const auto& alt : decision.alternatives) offers.push_back(&alt);
        // Runner-ups not tried (an earlier offer was claimed, or an error) go back at once; a
        // claimed or lost offer stays reserved until the hold ends.
        auto release_from = [&](std::size_t first) {
            std::lock_guard lock(decide_mu_);
            for (std::size_t k = first; k < offers.size(); ++k) reservations_.release(*offers[k]);
        };
        for (std::size_t k = 0; k < offers.size(); ++k) {
            const auto* offer = offers[k];
            auto claimed = try_claim(request, decision.kind, *offer, model, now);
            if (!claimed.ok()) {
                release_from(k);
                return claimed.status();
            }
            {
                std::lock_guard lock(decide_mu_);
                reservations_.settle(*offer, domain::steady_now());
            }
            if (*claimed) {
                release_from(k + 1);
                (*claimed)->explanation = absl::StrCat(decision.reason, "; ", explain(*offer));
                return std::move(**claimed);
            }
            // Lost the race for this offer: leave it out of the next decision too.
            for (auto id : offer->task_ids) excluded.excluded_tasks.insert(id);
            if (offer->type == domain::TaskType::kGatherEnvironmentInfo) {
                excluded.excluded_doors.insert(static_cast<domain::DoorId>(offer->goals.front().target_id));
            } else if (offer->type == domain::TaskType::kCharging) {
                excluded.excluded_stations.insert(
                    static_cast<domain::StationId>(offer->goals.front().target_id));
            }
        }
    }
    Assignment idle;
    idle.explanation = "every candidate was claimed by other robots meanwhile";
    idle.retry_after = std::chrono::seconds(1);
    return idle;
}

absl::StatusOr<std::optional<Assignment>> Dispatcher::try_claim(
    const domain::TaskRequest& request, allocator::DecisionKind kind,
    const allocator::Offer& offer, const domain::CostModel& model, domain::Timestamp now) {
    Assignment a;
    a.kind = kind;
    a.goals = offer.goals;
    a.cost = offer.cost;
    const auto lease = options_.lease;
    absl::StatusOr<std::vector<domain::Task>> claimed;
    switch (offer.type) {
        case domain::TaskType::kExecute:
            claimed = tasks_.claim_execute(request.robot_id, offer.task_ids, now, lease);
            break;
        case domain::TaskType::kGatherEnvironmentInfo: {
            const auto door = static_cast<domain::DoorId>(offer.goals.front().target_id);
            auto t = tasks_.create_and_claim_gather(request.robot_id, door, now, lease);
            if (t.ok()) {
                claimed = std::vector<domain::Task>{*t};
            } else {
                claimed = t.status();
            }
            a.door = door;
            break;
        }
        case domain::TaskType::kCharging: {
            const auto station = static_cast<domain::StationId>(offer.goals.front().target_id);
            auto t = tasks_.create_and_claim_charging(request.robot_id, station, now, lease);
            if (t.ok()) {
                claimed = std::vector<domain::Task>{*t};
            } else {
                claimed = t.status();
            }
            a.station = station;
            a.charge_to_pct = model.thresholds.charge_target_pct;
            break;
        }
    }
    if (!claimed.ok()) {
        if (db::is_lost_race(claimed.status())) return std::optional<Assignment>{};
        return claimed.status();
    }
    a.tasks = std::move(*claimed);
    a.attempt_token = a.tasks.empty() ? 0 : a.tasks.front().attempt_token;
    for (auto& g : a.goals) {
        if (!g.task_id && !a.tasks.empty()) g.task_id = a.tasks.front().id;
        std::optional<domain::DoorId> door;
        if (offer.type == domain::TaskType::kExecute) {
            if (auto room = building_.room_at(g.position)) {
                if (const auto* d = building_.door_of_room(*room)) door = d->id;
            }
        }
        a.goal_doors.push_back(door);
    }

    // Only now, for what was actually handed out, plan the full OMPL trajectory.
    std::vector<domain::Point2> points;
    for (const auto& g : a.goals) points.push_back(g.position);
    auto legs = planner_.plan_chain(request.pose, points);
    if (legs.ok()) {
        for (const auto& leg : *legs) {
            const bool skip_first = !a.path.empty() && !leg.empty();
            a.path.insert(a.path.end(), leg.begin() + (skip_first ? 1 : 0), leg.end());
        }
    } else {
        // The roadmap said reachable; a full plan can still fail near walls. The robot then
        // navigates goal to goal on its own (the goals carry the coordinates).
        spdlog::warn("planning the trajectory for robot {} failed: {}", request.robot_id,
                     std::string(legs.status().message()));
    }
    return std::optional<Assignment>{std::move(a)};
}

}  // namespace roomwise::services
