#include "allocator/execute_kind.hpp"

#include <algorithm>
#include <chrono>

#include "absl/strings/str_format.h"
#include "allocator/allocator.hpp"
#include "allocator/cost_functions.hpp"

namespace roomwise::allocator {

using domain::Point2;
using domain::TravelCost;

void ExecuteKind::collect(const DecisionContext& ctx, Decision& d, std::vector<Point2>& targets) {
    chains_ = form_chains(ctx.now, ctx.snapshot.pending_execute, ctx.snapshot.unfinished_ids,
                          ctx.options.excluded_tasks);
    d.stats.chains = chains_.size();
    d.stats.ineligible_tasks = chains_.ineligible;
    const auto& tasks = ctx.snapshot.pending_execute;
    for (std::size_t c = 0; c < chains_.size(); ++c) {
        targets.push_back(tasks[chains_.chain(c).front()].target);
    }
    door_at_.reserve(ctx.building.doors.size());
    for (const auto& door : ctx.building.doors) door_at_.emplace(door.id, door.position);
}

double ExecuteKind::leg_possibility(const DecisionContext& ctx, Point2 from, Point2 to,
                                    double depart_s, double duration_s) const {
    // Each door is placed along the leg by its share of the straight line from -> door -> to.
    double prod = 1.0;
    for (const domain::DoorId id : ctx.building.doors_between(from, to)) {
        double frac = 0.5;
        if (auto it = door_at_.find(id); it != door_at_.end()) {
            const double a = domain::distance_m(from, it->second);
            const double b = domain::distance_m(it->second, to);
            if (a + b > 0.0) frac = a / (a + b);
        }
        prod *= ctx.arrival_possibility(id, depart_s + frac * duration_s);
    }
    return prod;
}

std::optional<Scored> ExecuteKind::score(const DecisionContext& ctx, std::size_t c,
                                         const TravelCost& first, DecisionStats& stats) const {
    const auto& tasks = ctx.snapshot.pending_execute;
    const auto chain = chains_.chain(c);
    const domain::Task& head = tasks[chain.front()];
    CostInputs in;
    in.goals = static_cast<int>(chain.size());
    in.battery_pct = first.battery_pct;
    in.travel_s = first.duration_s;
    in.possibility = leg_possibility(ctx, ctx.here, head.target, 0.0, first.duration_s);
    in.priority = head.priority;
    for (std::size_t k = 1; k < chain.size(); ++k) {
        const domain::Task& prev = tasks[chain[k - 1]];
        const domain::Task& cur = tasks[chain[k]];
        ++stats.estimator_single_calls;
        const auto leg = ctx.estimator.estimate(prev.target, cur.target);
        if (!leg) return std::nullopt;
        in.possibility *= leg_possibility(ctx, prev.target, cur.target, in.travel_s, leg->duration_s);
        in.battery_pct += leg->battery_pct;
        in.travel_s += leg->duration_s;
        in.priority = std::max(in.priority, cur.priority);
    }
    domain::Timestamp since = head.created_at;
    if (head.earliest_start && *head.earliest_start > since) since = *head.earliest_start;
    in.waiting_s = std::max(0.0, std::chrono::duration<double>(ctx.now - since).count());
    Scored sc{c, 0.0, head.id, execute_cost(in, ctx.model.execute, ctx.config.waiting_horizon_s),
              in};
    sc.cost = sc.terms.sum();
    return sc;
}

bool ExecuteKind::offer(const DecisionContext& ctx,
                        std::span<const std::optional<TravelCost>> first_legs,
                        const std::string& why_not_before, Decision& d, std::string& why_not) {
    const auto& th = ctx.model.thresholds;
    const auto& tasks = ctx.snapshot.pending_execute;
    std::unordered_map<std::size_t, TravelCost> first_legs_exact;  // chain index -> exact leg
    std::vector<Scored> scored;
    scored.reserve(chains_.size());
    for (std::size_t c = 0; c < chains_.size(); ++c) {
        const auto& first = first_legs[c];
        if (!first) {
            ++d.stats.unreachable;
            continue;
        }
        // The trip alone already breaks the reserve: no need to plan further legs.
        if (ctx.battery_pct - first->battery_pct < th.reserve_battery_pct) {
            ++d.stats.reserve_rejected;
            continue;
        }
        auto sc = score(ctx, c, *first, d.stats);
        if (!sc) {
            ++d.stats.unreachable;
            continue;
        }
        if (ctx.battery_pct - sc->inputs.battery_pct < th.reserve_battery_pct) {
            ++d.stats.reserve_rejected;
            continue;
        }
        scored.push_back(*sc);
    }
    rank(scored);
    // Re-cost the best few with exact first legs (one batch, sharing the coarse search).
    refine_best(
        scored, ctx.config.refine_best, ctx.estimator, ctx.here,
        [&](const Scored& sc) { return tasks[chains_.chain(sc.index).front()].target; },
        [&](const Scored& sc, const TravelCost& leg) {
            auto out = score(ctx, sc.index, leg, d.stats);
            if (out) first_legs_exact.emplace(sc.index, leg);
            return out;
        },
        d.stats);
    d.candidates_considered += scored.size();
    std::erase_if(scored, [&](const Scored& sc) {
        if (sc.cost < ctx.model.execute.threshold) return false;
        ++d.stats.above_threshold;
        return true;
    });
    // Check the reserve lazily, best first, until the winner and the alternatives are found.
    for (const auto& sc : scored) {
        if (offer_count(d) >= ctx.wanted) break;
        const auto chain = chains_.chain(sc.index);
        const auto left = ctx.reserve_after(tasks[chain.back()].target, sc.inputs.battery_pct, d.stats);
        if (!left || *left < th.reserve_battery_pct) {
            ++d.stats.reserve_rejected;
            continue;
        }
        Offer o;
        o.type = domain::TaskType::kExecute;
        o.task_ids.reserve(chain.size());
        o.goals.reserve(chain.size());
        // Arrival times: re-derive the cumulative durations (cheap: the estimator caches legs).
        const auto exact_first = first_legs_exact.find(sc.index);
        double t = exact_first != first_legs_exact.end() ? exact_first->second.duration_s
                                                         : first_legs[sc.index]->duration_s;
        for (std::size_t k = 0; k < chain.size(); ++k) {
            const domain::Task& task = tasks[chain[k]];
            if (k > 0) {
                ++d.stats.estimator_single_calls;
                // Re-planned legs are cached by the real estimator; a leg that vanished since
                // the costing (it should not) only makes the arrival times optimistic.
                if (const auto leg = ctx.estimator.estimate(tasks[chain[k - 1]].target, task.target)) {
                    t += leg->duration_s;
                }
            }
            o.task_ids.push_back(task.id);
            o.goals.push_back(Goal{task.target_id, task.id, task.target, after(ctx.now, t)});
        }
        o.cost = sc.cost;
        o.terms = sc.terms;
        o.inputs = sc.inputs;
        o.inputs.reserve_after_pct = *left;
        add_offer(d, std::move(o));
    }
    if (d.offer) {
        d.reason = absl::StrFormat(
            "%s%sexecute: chain of %d task(s) starting at task %d, cost %.3f < threshold %.3f "
            "(battery %.3f, waiting %.3f, possibility %.3f, priority %.3f), %d chains",
            why_not_before, why_not_before.empty() ? "" : "; ", d.offer->task_ids.size(),
            d.offer->task_ids.front(), d.offer->cost, ctx.model.execute.threshold,
            d.offer->terms.battery, d.offer->terms.waiting, d.offer->terms.possibility,
            d.offer->terms.priority, chains_.size());
        return true;
    }
    why_not = absl::StrFormat(
        "no execute task offered (%d chains, %d above threshold %.3f, %d unreachable, %d "
        "breaking the %.1f%% reserve)",
        chains_.size(), d.stats.above_threshold, ctx.model.execute.threshold, d.stats.unreachable,
        d.stats.reserve_rejected, th.reserve_battery_pct);
    return false;
}

}  // namespace roomwise::allocator
