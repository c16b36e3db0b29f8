#include "allocator/gather_kind.hpp"

#include <algorithm>

#include "absl/strings/str_format.h"
#include "allocator/allocator.hpp"
#include "allocator/cost_functions.hpp"

namespace roomwise::allocator {

using domain::TravelCost;

void GatherKind::collect(const DecisionContext& ctx, Decision& d,
                         std::vector<domain::Point2>& targets) {
    if (!ctx.model.thresholds.gather_enabled) return;
    const auto& doors = ctx.snapshot.doors;
    candidates_.reserve(doors.size());
    for (std::size_t i = 0; i < doors.size(); ++i) {
        const auto& ds = doors[i];
        if (ctx.options.excluded_doors.contains(ds.door.id) ||
            (ds.is_used && ctx.config.skip_used_doors)) {
            ++d.stats.excluded;
            continue;
        }
        // A door measured moments ago teaches nothing new: without this a robot standing
        // at a door would be sent to it again and again.
        if (ds.last_update &&
            domain::Seconds(ctx.now - *ds.last_update).count() < ctx.config.min_door_staleness_s) {
            ++d.stats.excluded;
            continue;
        }
        candidates_.push_back(i);
        targets.push_back(ds.door.position);
    }
}

Scored GatherKind::score(const DecisionContext& ctx, std::size_t j, const TravelCost& leg) const {
    const auto& ds = ctx.snapshot.doors[candidates_[j]];
    const double cap_s = ctx.config.door_staleness_cap_s;
    CostInputs in;
    in.goals = 1;
    in.battery_pct = leg.battery_pct;
    in.travel_s = leg.duration_s;
    in.staleness_s =
        ds.last_update
            ? std::min(cap_s, std::max(0.0, domain::Seconds(ctx.now - *ds.last_update).count()))
            : cap_s;
    in.possibility = ctx.arrival_possibility(ds.door.id, leg.duration_s);
    in.is_used = ds.is_used;
    Scored sc{j, 0.0, ds.door.id, door_cost(in, ctx.model.door, cap_s), in};
    if (held_back_ != nullptr) {
        // The tasks a look may release: those held back behind the door, each as likely to
        // be released as the door is to be open on arrival. Ahead of every eq. 3.3 cost.
        if (const auto it = held_back_->find(ds.door.id); it != held_back_->end()) {
            sc.terms.waiting = -ctx.config.expected.gather_release_value * it->second *
                               std::clamp(in.possibility, 0.0, 1.0);
        }
    }
    sc.cost = sc.terms.sum();
    return sc;
}

bool GatherKind::offer(const DecisionContext& ctx,
                       std::span<const std::optional<TravelCost>> legs,
                       const std::string& why_not_before, Decision& d, std::string& why_not) {
    const auto& th = ctx.model.thresholds;
    if (!th.gather_enabled) {
        why_not = "gathering disabled";
        return false;
    }
    std::vector<Scored> doors;
    doors.reserve(candidates_.size());
    for (std::size_t j = 0; j < candidates_.size(); ++j) {
        const auto& leg = legs[j];
        if (!leg) {
            ++d.stats.unreachable;
            continue;
        }
        if (ctx.battery_pct - leg->battery_pct < th.reserve_battery_pct) {
            ++d.stats.reserve_rejected;
            continue;
        }
        ++d.candidates_considered;
        doors.push_back(score(ctx, j, *leg));
    }
    rank(doors);
    // As for chains: re-cost the best few doors with exact legs.
    refine_best(
        doors, ctx.config.refine_best, ctx.estimator, ctx.here,
        [&](const Scored& sc) { return ctx.snapshot.doors[candidates_[sc.index]].door.position; },
        [&](const Scored& sc, const TravelCost& leg) {
            return std::optional<Scored>(score(ctx, sc.index, leg));
        },
        d.stats);
    for (const auto& sc : doors) {
        if (offer_count(d) >= ctx.wanted) break;
        const auto& ds = ctx.snapshot.doors[candidates_[sc.index]];
        const auto left = ctx.reserve_after(ds.door.position, sc.inputs.battery_pct, d.stats);
        if (!left || *left < th.reserve_battery_pct) {
            ++d.stats.reserve_rejected;
            continue;
        }
        Offer o;
        o.type = domain::TaskType::kGatherEnvironmentInfo;
        o.goals.push_back(
            Goal{ds.door.id, std::nullopt, ds.door.position, after(ctx.now, sc.inputs.travel_s)});
        o.cost = sc.cost;
        o.terms = sc.terms;
        o.inputs = sc.inputs;
        o.inputs.reserve_after_pct = *left;
        add_offer(d, std::move(o));
    }
    if (d.offer) {
        d.reason = absl::StrFormat(
            "%s%sgather at door %d, cost %.3f (battery %.3f, time %.3f, possibility %.3f, "
            "is_used %.3f)",
            why_not_before, why_not_before.empty() ? "" : "; ", d.offer->goals.front().target_id,
            d.offer->cost, d.offer->terms.battery, d.offer->terms.time, d.offer->terms.possibility,
            d.offer->terms.is_used);
        return true;
    }
    why_not = absl::StrFormat(
        "no door to gather (%d doors, %d excluded or used, all others unreachable or breaking "
        "the reserve)",
        ctx.snapshot.doors.size(), ctx.snapshot.doors.size() - candidates_.size());
    return false;
}

}  // namespace roomwise::allocator
