#include "services/dispatcher.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "services/offer_claim.hpp"

namespace roomwise::services {

Dispatcher::Dispatcher(TaskStore& tasks, const allocator::Allocator& allocator,
                       const PathPlanner& planner, const domain::Building& building,
                       const domain::Clock& clock, CostModelSource model, Options options,
                       PlanBoard* plans)
    : tasks_(tasks), allocator_(allocator), planner_(planner), building_(building), clock_(clock),
      model_(std::move(model)), options_(options), plans_(plans),
      reservations_(options.reservation_hold),
      snapshots_({[this] { return tasks_.load_snapshot(); }, [this] { return tasks_.changes(); },
                  [this] { return options_.steady(); }},
                 options.snapshot_max_age) {}

std::string explain(const allocator::Offer& o) {
    return absl::StrFormat(
        "cost %.3f = battery %.3f + waiting %.3f + possibility %.3f + priority %.3f + time %.3f + "
        "is_used %.3f (B=%.2f%% over %d goal(s), p=%.3f, travel %.0fs)",
        o.cost, o.terms.battery, o.terms.waiting, o.terms.possibility, o.terms.priority,
        o.terms.time, o.terms.is_used, o.inputs.battery_pct, o.inputs.goals, o.inputs.possibility,
        o.inputs.travel_s);
}

bool Dispatcher::fleet_assignment() const {
    const auto& c = allocator_.config();
    return c.policy == allocator::DispatchPolicy::kExpected && c.expected.fleet.enabled;
}

void Dispatcher::note_answer(const domain::TaskRequest& request, const Assignment& answer,
                             domain::Timestamp now) {
    if (!fleet_assignment()) return;
    if (answer.kind == allocator::DecisionKind::kIdle) {
        // It asks again after retry_after, from where it stands.
        fleet_.free_at(request.robot_id, request.pose.position(),
                       now + std::max(answer.retry_after, options_.idle_retry_floor));
    } else if (answer.kind == allocator::DecisionKind::kCharging || answer.goals.empty()) {
        fleet_.away(request.robot_id);
    } else {
        const auto& last = answer.goals.back();
        fleet_.free_at(request.robot_id, last.position, std::max(now, last.expected_arrival));
    }
}

absl::StatusOr<Assignment> Dispatcher::request_task(const domain::TaskRequest& request) {
    auto answer = decide_and_claim(request);
    if (answer.ok()) note_answer(request, *answer, clock_.now());
    return answer;
}

absl::StatusOr<Assignment> Dispatcher::decide_and_claim(const domain::TaskRequest& request) {
    const auto model = model_();
    allocator::AllocateOptions excluded;
    if (fleet_assignment()) excluded.other_robots = fleet_.others(request.robot_id, clock_.now());
    std::optional<ReservationTime> lost_at;  // a claim race was lost then: see its winner
    for (int round = 0; round < options_.max_decisions; ++round) {
        const auto now = clock_.now();
        const auto asked = options_.steady();
        const auto loaded = snapshots_.get(lost_at);
        const auto& snapshot = *loaded.snapshot;
        const auto snapshot_loaded = loaded.started;
        const auto decide_from = options_.steady();
        stages_.snapshot.record(decide_from - asked);
        auto decided = decide_and_reserve(now, request, snapshot, model, excluded, snapshot_loaded);
        stages_.decide.record(options_.steady() - decide_from);
        if (!decided) continue;  // every offer was taken by concurrent decisions: reload
        auto& decision = decided->decision;
        if (plans_) plans_->post(now, decision.plans, snapshot.pending_execute);
        if (decision.kind == allocator::DecisionKind::kIdle || !decision.offer) {
            Assignment idle;
            idle.kind = allocator::DecisionKind::kIdle;
            idle.explanation = decision.reason;
            idle.retry_after = decision.retry_after;
            if (decided->saw_reservations) {
                // Work may have been left out only because other requests were claiming it
                // just now; if they lose their race it is free again in a moment.
                idle.retry_after = std::min(idle.retry_after, std::chrono::seconds(1));
            }
            return idle;
        }
        std::vector<const allocator::Offer*> offers{&*decision.offer};
        for (const auto& alt : decision.alternatives) offers.push_back(&alt);
        for (std::size_t k = 0; k < offers.size(); ++k) {
            const auto* offer = offers[k];
            if (k > 0) {
                // A runner-up is reserved only when its turn comes, so that it is not kept from
                // other requests while this one is still claiming its first choice.
                std::lock_guard lock(reservations_mu_);
                const auto at = options_.steady();
                if (reservations_.conflicts(*offer, snapshot_loaded, at)) continue;
                reservations_.reserve(*offer, at);
            }
            auto claimed = try_claim(request, decision.kind, *offer, model, now);
            if (!claimed.ok()) {
                std::lock_guard lock(reservations_mu_);
                reservations_.release(*offer);
                return claimed.status();
            }
            {
                // A claimed or lost offer stays reserved until the hold ends.
                std::lock_guard lock(reservations_mu_);
                reservations_.settle(*offer, options_.steady());
            }
            if (*claimed) {
                (*claimed)->explanation = absl::StrCat(decision.reason, "; ", explain(*offer));
                (*claimed)->idle_attempt = decision.stats.idle_attempt != 0;
                return std::move(**claimed);
            }
            // Lost the race for this offer: leave it out of the next decision too.
            lost_at = options_.steady();
            offer_claim(offer->type).exclude(*offer, excluded);
        }
    }
    Assignment idle;
    idle.explanation = "every candidate was claimed by other robots meanwhile";
    idle.retry_after = std::chrono::seconds(1);
    return idle;
}

std::optional<Dispatcher::Decided> Dispatcher::decide_and_reserve(
    domain::Timestamp now, const domain::TaskRequest& request,
    const domain::AllocationSnapshot& snapshot, const domain::CostModel& model,
    const allocator::AllocateOptions& excluded, ReservationTime snapshot_loaded) {
    for (int attempt = 0; attempt < kDecideAttempts; ++attempt) {
        allocator::AllocateOptions options = excluded;
        {
            std::lock_guard lock(reservations_mu_);
            reservations_.exclude_reserved(options, snapshot_loaded, options_.steady());
        }
        const bool saw_reservations =
            options.excluded_tasks.size() + options.excluded_doors.size() +
                options.excluded_stations.size() >
            excluded.excluded_tasks.size() + excluded.excluded_doors.size() +
                excluded.excluded_stations.size();
        // The allocator runs outside the lock, in parallel with other requests' decisions.
        Decided out{allocator_.decide(now, request, snapshot, model, options), saw_reservations};
        auto& decision = out.decision;
        if (decision.kind == allocator::DecisionKind::kIdle || !decision.offer) return out;
        std::lock_guard lock(reservations_mu_);
        // Offers another decision reserved meanwhile are dropped, in rank order; the first one
        // left is reserved now, the runner-ups when their turn comes (request_task).
        const auto at = options_.steady();
        std::vector<allocator::Offer> kept;
        if (!reservations_.conflicts(*decision.offer, snapshot_loaded, at)) {
            kept.push_back(std::move(*decision.offer));
        }
        for (auto& alt : decision.alternatives) {
            if (!reservations_.conflicts(alt, snapshot_loaded, at)) kept.push_back(std::move(alt));
        }
        if (kept.empty()) continue;  // all taken: decide again around the new reservations
        reservations_.reserve(kept.front(), at);
        decision.offer = std::move(kept.front());
        decision.alternatives.assign(std::make_move_iterator(kept.begin() + 1),
                                     std::make_move_iterator(kept.end()));
        return out;
    }
    return std::nullopt;
}

absl::StatusOr<std::optional<Assignment>> Dispatcher::try_claim(
    const domain::TaskRequest& request, allocator::DecisionKind kind,
    const allocator::Offer& offer, const domain::CostModel& model, domain::Timestamp now) {
    Assignment a;
    a.kind = kind;
    a.goals = offer.goals;
    a.cost = offer.cost;
    const auto lease = options_.lease;
    const auto claim_from = options_.steady();
    auto claimed = offer_claim(offer.type).claim(tasks_, request.robot_id, offer, now, lease);
    if (offer.type == domain::TaskType::kGatherEnvironmentInfo) {
        a.door = static_cast<domain::DoorId>(offer.goals.front().target_id);
    } else if (offer.type == domain::TaskType::kCharging) {
        a.station = static_cast<domain::StationId>(offer.goals.front().target_id);
        a.charge_to_pct = model.thresholds.charge_target_pct;
    }
    stages_.claim.record(options_.steady() - claim_from);
    if (!claimed.ok()) {
        if (is_lost_race(claimed.status())) return std::optional<Assignment>{};
        return claimed.status();
    }
    a.tasks = std::move(*claimed);
    if (plans_ && !a.tasks.empty()) {
        std::vector<domain::TaskId> handed_out;
        for (const auto& t : a.tasks) handed_out.push_back(t.id);
        plans_->forget(handed_out);
    }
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
    const auto plan_from = options_.steady();
    auto legs = planner_.plan_chain(request.pose, points);
    stages_.plan.record(options_.steady() - plan_from);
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
