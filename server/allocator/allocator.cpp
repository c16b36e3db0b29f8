#include "allocator/allocator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "absl/strings/str_format.h"
#include "allocator/chains.hpp"
#include "allocator/cost_functions.hpp"

namespace roomwise::allocator {
namespace {

/// Adds an offer in rank order: the first becomes the decision's offer, later ones runner-ups.
void add_offer(Decision& d, Offer o) {
    if (!d.offer) {
        d.offer = std::move(o);
    } else {
        d.alternatives.push_back(std::move(o));
    }
}

/// Offers the decision holds so far (the chosen one and its runner-ups).
std::size_t offer_count(const Decision& d) { return d.alternatives.size() + (d.offer ? 1 : 0); }

using domain::Point2;
using domain::Timestamp;
using domain::TravelCost;

Timestamp after(Timestamp now, double seconds) {
    return now + std::chrono::duration_cast<domain::Duration>(domain::Seconds(seconds));
}

/// A costed candidate before it becomes an Offer; cheap to sort.
struct Scored {
    std::size_t index = 0;  ///< chain, door or station index
    double cost = 0.0;
    domain::TaskId tie = 0;  ///< deterministic tie-break (first task / door / station id)
    CostTerms terms;
    CostInputs inputs;
};

void rank(std::span<Scored> v) {
    std::sort(v.begin(), v.end(), [](const Scored& a, const Scored& b) {
        if (a.cost != b.cost) return a.cost < b.cost;
        return a.tie < b.tie;
    });
}

/// Re-costs the first `k` of `ranked` (sorted by coarse cost) with exact legs from `from`, one
/// batch, and ranks them again. `target_of(sc)` is a candidate's first goal; `rescore(sc, leg)`
/// its new score, or nullopt to drop it (counted as unreachable). Exact costs are not above
/// coarse ones, so the refined candidates stay ahead of the rest.
template <class TargetOf, class Rescore>
void refine_best(std::vector<Scored>& ranked, std::size_t k,
                 const domain::TravelCostEstimator& est, Point2 from, TargetOf target_of,
                 Rescore rescore, DecisionStats& stats) {
    k = std::min(k, ranked.size());
    if (k == 0) return;
    std::vector<Point2> targets;
    targets.reserve(k);
    for (std::size_t i = 0; i < k; ++i) targets.push_back(target_of(ranked[i]));
    ++stats.estimator_batch_calls;
    const auto exact = est.estimate_many(from, targets);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < k; ++i) {
        std::optional<Scored> sc;
        if (exact[i]) sc = rescore(ranked[i], *exact[i]);
        if (!sc) {
            ++stats.unreachable;
            continue;
        }
        ranked[kept++] = *sc;
    }
    ranked.erase(ranked.begin() + static_cast<std::ptrdiff_t>(kept),
                 ranked.begin() + static_cast<std::ptrdiff_t>(k));
    rank(std::span(ranked).first(kept));
}

/// Battery (percent) to the nearest reachable station from `from`; nullopt if none is
/// reachable. One batch query.
std::optional<double> battery_to_nearest_station(const domain::TravelCostEstimator& est,
                                                 Point2 from, std::span<const Point2> stations,
                                                 DecisionStats& stats) {
    // `from` is a task's goal or a door: a static point, so single-trip queries, which the real
    // estimator caches per pair, make the reserve check free after a task's first decision.
    std::optional<double> best;
    for (const auto& station : stations) {
        ++stats.estimator_single_calls;
        const auto c = est.estimate(from, station);
        if (c && (!best || c->battery_pct < *best)) best = c->battery_pct;
    }
    return best;
}

/// Sends the robot to the cheapest station (eq. 3.4). `costs[i]` is the trip to
/// snapshot.stations[i].
Decision decide_charging(Timestamp now, const domain::TaskRequest& request,
                         const domain::AllocationSnapshot& snapshot, const domain::CostModel& model,
                         const AllocateOptions& options,
                         std::span<const std::optional<TravelCost>> costs, std::string why,
                         const AllocatorConfig& config, Decision d) {
    std::vector<Scored> scored;
    scored.reserve(snapshot.stations.size());
    for (std::size_t i = 0; i < snapshot.stations.size(); ++i) {
        const auto& s = snapshot.stations[i];
        if (options.excluded_stations.contains(s.station.id)) {
            ++d.stats.excluded;
            continue;
        }
        if (!costs[i]) {
            ++d.stats.unreachable;
            continue;
        }
        CostInputs in;
        in.battery_pct = costs[i]->battery_pct;
        in.goals = 1;
        in.travel_s = costs[i]->duration_s;
        // T_remain is 0 for a free station and for one already held by this robot.
        const bool ours = s.robot_id && *s.robot_id == request.robot_id;
        in.remaining_s = (s.status == domain::StationStatus::kFree || ours)
                             ? 0.0
                             : std::max(0.0, s.remaining.count());
        in.reserve_after_pct = request.battery_pct - in.battery_pct;
        Scored sc{i, 0.0, s.station.id, station_cost(in, model.station), in};
        sc.cost = sc.terms.sum();
        scored.push_back(sc);
        ++d.candidates_considered;
    }
    if (scored.empty()) {
        d.kind = DecisionKind::kIdle;
        d.reason = absl::StrFormat(
            "%s, but no charging station is reachable (%d stations, %d "
            "excluded)",
            why, snapshot.stations.size(), d.stats.excluded);
        d.retry_after = config.idle_retry_after;
        return d;
    }
    rank(scored);
    const std::size_t keep = std::min(scored.size(), 1 + options.max_alternatives);
    for (std::size_t k = 0; k < keep; ++k) {
        const auto& sc = scored[k];
        const auto& s = snapshot.stations[sc.index];
        Offer o;
        o.type = domain::TaskType::kCharging;
        o.goals.push_back(
            Goal{s.station.id, std::nullopt, s.station.position, after(now, sc.inputs.travel_s)});
        o.cost = sc.cost;
        o.terms = sc.terms;
        o.inputs = sc.inputs;
        add_offer(d, std::move(o));
    }
    d.kind = DecisionKind::kCharging;
    d.reason = absl::StrFormat(
        "%s: station %d, cost %.3f (battery %.3f + time %.3f), %d "
        "candidates",
        why, d.offer->goals.front().target_id, d.offer->cost, d.offer->terms.battery,
        d.offer->terms.time, d.candidates_considered);
    return d;
}

}  // namespace

std::string_view to_string(DecisionKind k) {
    switch (k) {
        case DecisionKind::kCharging:
            return "Charging";
        case DecisionKind::kExecute:
            return "Execute";
        case DecisionKind::kGather:
            return "GatherEnvironmentInfo";
        case DecisionKind::kIdle:
            return "Idle";
    }
    return "Unknown";
}

absl::Status validate(const AllocatorConfig& c) {
    if (!(c.waiting_horizon_s > 0.0) || !std::isfinite(c.waiting_horizon_s)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator waiting_horizon_s must be a positive number of seconds, got %g",
            c.waiting_horizon_s));
    }
    if (!(c.door_staleness_cap_s > 0.0) || !std::isfinite(c.door_staleness_cap_s)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator door_staleness_cap_s must be a positive number of seconds, got %g",
            c.door_staleness_cap_s));
    }
    if (!(c.min_door_staleness_s >= 0.0) || !std::isfinite(c.min_door_staleness_s)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator min_door_staleness_s must be >= 0 seconds, got %g", c.min_door_staleness_s));
    }
    if (c.refine_best < 1) {
        return absl::InvalidArgumentError("allocator refine_best must be at least 1, got 0");
    }
    if (!(c.arrival_window_fraction >= 0.0) || !std::isfinite(c.arrival_window_fraction)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator arrival_window_fraction must be >= 0, got %g", c.arrival_window_fraction));
    }
    if (!(c.arrival_window_min_s >= 0.0) || !std::isfinite(c.arrival_window_min_s)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator arrival_window_min_s must be >= 0 seconds, got %g", c.arrival_window_min_s));
    }
    if (c.idle_retry_after.count() <= 0) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator idle_retry_after must be positive, got %d s", c.idle_retry_after.count()));
    }
    return absl::OkStatus();
}

double Allocator::arrival_possibility(domain::DoorId door, Timestamp now, double eta_s) const {
    const double half_s =
        std::max(config_.arrival_window_min_s, config_.arrival_window_fraction * eta_s);
    return lookup_.possibility_around(
        door, after(now, eta_s),
        std::chrono::duration_cast<domain::Duration>(std::chrono::duration<double>(half_s)));
}

Allocator::Allocator(const domain::Building& building, const domain::TravelCostEstimator& estimator,
                     const domain::OpenPossibilityLookup& lookup, AllocatorConfig config)
    : building_(building), estimator_(estimator), lookup_(lookup), config_(config) {
    if (auto s = validate(config_); !s.ok()) throw std::invalid_argument(std::string(s.message()));
}

Decision Allocator::decide(Timestamp now, const domain::TaskRequest& request,
                           const domain::AllocationSnapshot& snapshot,
                           const domain::CostModel& model, const AllocateOptions& options) const {
    Decision d;
    const Point2 here = request.pose.position();
    const auto& th = model.thresholds;
    const double battery = request.battery_pct;

    std::vector<Point2> station_pos;
    station_pos.reserve(snapshot.stations.size());
    for (const auto& s : snapshot.stations) station_pos.push_back(s.station.position);

    // 1. Charging (strictly below the threshold, thesis 4.3.1 step 1).
    if (battery < th.charging_battery_pct) {
        ++d.stats.estimator_batch_calls;
        const auto costs = estimator_.estimate_many(here, station_pos);
        return decide_charging(
            now, request, snapshot, model, options, costs,
            absl::StrFormat("battery %.1f%% below %.1f%%", battery, th.charging_battery_pct),
            config_, std::move(d));
    }

    // 2. Execute. One batch from the robot: first goals, then doors.
    const ChainSet chains =
        form_chains(now, snapshot.pending_execute, snapshot.unfinished_ids, options.excluded_tasks);
    d.stats.chains = chains.size();
    d.stats.ineligible_tasks = chains.ineligible;
    const auto& tasks = snapshot.pending_execute;

    std::vector<std::size_t> door_candidates;  // indices into snapshot.doors
    if (th.gather_enabled) {
        door_candidates.reserve(snapshot.doors.size());
        for (std::size_t i = 0; i < snapshot.doors.size(); ++i) {
            const auto& ds = snapshot.doors[i];
            if (options.excluded_doors.contains(ds.door.id) ||
                (ds.is_used && config_.skip_used_doors)) {
                ++d.stats.excluded;
                continue;
            }
            // A door measured moments ago teaches nothing new: without this a robot standing
            // at a door would be sent to it again and again.
            if (ds.last_update &&
                domain::Seconds(now - *ds.last_update).count() < config_.min_door_staleness_s) {
                ++d.stats.excluded;
                continue;
            }
            door_candidates.push_back(i);
        }
    }
    std::vector<Point2> targets;
    targets.reserve(chains.size() + door_candidates.size());
    for (std::size_t c = 0; c < chains.size(); ++c) {
        targets.push_back(tasks[chains.chain(c).front()].target);
    }
    for (std::size_t i : door_candidates) targets.push_back(snapshot.doors[i].door.position);
    // Coarse costs rank everything; the best few are re-costed exactly below. Coarse costs are
    // never below exact ones, so a reserve or threshold test passed on them holds exactly too.
    ++d.stats.estimator_batch_calls;
    const auto from_here = estimator_.estimate_many_coarse(here, targets);
    const std::span<const std::optional<TravelCost>> first_legs(from_here.data(), chains.size());
    const std::span<const std::optional<TravelCost>> door_legs(from_here.data() + chains.size(),
                                                               door_candidates.size());

    // Door positions by id, to place each door along its leg.
    std::unordered_map<domain::DoorId, Point2> door_at;
    door_at.reserve(building_.doors.size());
    for (const auto& door : building_.doors) door_at.emplace(door.id, door.position);

    // Product of the open possibilities of the doors a leg passes, each looked up at the time
    // the robot is expected to reach it: the leg's departure plus the share of its duration
    // given by the door's place along the straight line from -> door -> to.
    auto leg_possibility = [&](Point2 from, Point2 to, double depart_s, double duration_s) {
        double prod = 1.0;
        for (const domain::DoorId id : building_.doors_between(from, to)) {
            double frac = 0.5;
            if (auto it = door_at.find(id); it != door_at.end()) {
                const double a = domain::distance_m(from, it->second);
                const double b = domain::distance_m(it->second, to);
                if (a + b > 0.0) frac = a / (a + b);
            }
            prod *= arrival_possibility(id, now, depart_s + frac * duration_s);
        }
        return prod;
    };

    const bool have_stations = !station_pos.empty();
    // Without any station there is nothing to keep a reserve for; the check is skipped.
    auto reserve_after = [&](Point2 last, double trip_pct) -> std::optional<double> {
        if (!have_stations) return battery - trip_pct;
        const auto to_station = battery_to_nearest_station(estimator_, last, station_pos, d.stats);
        if (!to_station) return std::nullopt;
        return battery - trip_pct - *to_station;
    };

    // A chain's eq. 3.2 inputs and cost with first leg `first`; nullopt when a later leg is
    // unreachable. The reserve test of the whole trip comes later, lazily.
    auto score_chain = [&](std::size_t c, const TravelCost& first) -> std::optional<Scored> {
        const auto chain = chains.chain(c);
        const domain::Task& head = tasks[chain.front()];
        CostInputs in;
        in.goals = static_cast<int>(chain.size());
        in.battery_pct = first.battery_pct;
        in.travel_s = first.duration_s;
        in.possibility = leg_possibility(here, head.target, 0.0, first.duration_s);
        in.priority = head.priority;
        for (std::size_t k = 1; k < chain.size(); ++k) {
            const domain::Task& prev = tasks[chain[k - 1]];
            const domain::Task& cur = tasks[chain[k]];
            ++d.stats.estimator_single_calls;
            const auto leg = estimator_.estimate(prev.target, cur.target);
            if (!leg) return std::nullopt;
            in.possibility *=
                leg_possibility(prev.target, cur.target, in.travel_s, leg->duration_s);
            in.battery_pct += leg->battery_pct;
            in.travel_s += leg->duration_s;
            in.priority = std::max(in.priority, cur.priority);
        }
        Timestamp since = head.created_at;
        if (head.earliest_start && *head.earliest_start > since) since = *head.earliest_start;
        in.waiting_s = std::max(0.0, std::chrono::duration<double>(now - since).count());
        Scored sc{c, 0.0, head.id, execute_cost(in, model.execute, config_.waiting_horizon_s), in};
        sc.cost = sc.terms.sum();
        return sc;
    };

    std::unordered_map<std::size_t, TravelCost> first_legs_exact;  // chain index -> exact leg
    std::vector<Scored> scored;
    scored.reserve(chains.size());
    for (std::size_t c = 0; c < chains.size(); ++c) {
        const auto& first = first_legs[c];
        if (!first) {
            ++d.stats.unreachable;
            continue;
        }
        // The trip alone already breaks the reserve: no need to plan further legs.
        if (battery - first->battery_pct < th.reserve_battery_pct) {
            ++d.stats.reserve_rejected;
            continue;
        }
        auto sc = score_chain(c, *first);
        if (!sc) {
            ++d.stats.unreachable;
            continue;
        }
        if (battery - sc->inputs.battery_pct < th.reserve_battery_pct) {
            ++d.stats.reserve_rejected;
            continue;
        }
        scored.push_back(*sc);
    }
    rank(scored);
    // Re-cost the best few with exact first legs (one batch, sharing the coarse search).
    refine_best(
        scored, config_.refine_best, estimator_, here,
        [&](const Scored& sc) { return tasks[chains.chain(sc.index).front()].target; },
        [&](const Scored& sc, const TravelCost& leg) {
            auto out = score_chain(sc.index, leg);
            if (out) first_legs_exact.emplace(sc.index, leg);
            return out;
        },
        d.stats);
    d.candidates_considered += scored.size();
    std::erase_if(scored, [&](const Scored& sc) {
        if (sc.cost < model.execute.threshold) return false;
        ++d.stats.above_threshold;
        return true;
    });
    // Check the reserve lazily, best first, until the winner and the alternatives are found.
    const std::size_t wanted = 1 + options.max_alternatives;
    for (const auto& sc : scored) {
        if (offer_count(d) >= wanted) break;
        const auto chain = chains.chain(sc.index);
        const auto left = reserve_after(tasks[chain.back()].target, sc.inputs.battery_pct);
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
                if (const auto leg = estimator_.estimate(tasks[chain[k - 1]].target, task.target)) {
                    t += leg->duration_s;
                }
            }
            o.task_ids.push_back(task.id);
            o.goals.push_back(Goal{task.target_id, task.id, task.target, after(now, t)});
        }
        o.cost = sc.cost;
        o.terms = sc.terms;
        o.inputs = sc.inputs;
        o.inputs.reserve_after_pct = *left;
        add_offer(d, std::move(o));
    }
    if (d.offer) {
        d.kind = DecisionKind::kExecute;
        d.reason = absl::StrFormat(
            "execute: chain of %d task(s) starting at task %d, cost %.3f < threshold %.3f "
            "(battery %.3f, waiting %.3f, possibility %.3f, priority %.3f), %d chains",
            d.offer->task_ids.size(), d.offer->task_ids.front(), d.offer->cost,
            model.execute.threshold, d.offer->terms.battery, d.offer->terms.waiting,
            d.offer->terms.possibility, d.offer->terms.priority, chains.size());
        return d;
    }
    const std::string no_execute = absl::StrFormat(
        "no execute task offered (%d chains, %d above threshold %.3f, %d unreachable, %d "
        "breaking the %.1f%% reserve)",
        chains.size(), d.stats.above_threshold, model.execute.threshold, d.stats.unreachable,
        d.stats.reserve_rejected, th.reserve_battery_pct);

    // 3. Gather environment information.
    if (th.gather_enabled) {
        // Door candidate j's eq. 3.3 inputs and cost with leg `leg`.
        auto score_door = [&](std::size_t j, const TravelCost& leg) {
            const auto& ds = snapshot.doors[door_candidates[j]];
            CostInputs in;
            in.goals = 1;
            in.battery_pct = leg.battery_pct;
            in.travel_s = leg.duration_s;
            in.staleness_s =
                ds.last_update
                    ? std::min(config_.door_staleness_cap_s,
                               std::max(0.0, domain::Seconds(now - *ds.last_update).count()))
                    : config_.door_staleness_cap_s;
            in.possibility = arrival_possibility(ds.door.id, now, leg.duration_s);
            in.is_used = ds.is_used;
            Scored sc{j, 0.0, ds.door.id, door_cost(in, model.door, config_.door_staleness_cap_s),
                      in};
            sc.cost = sc.terms.sum();
            return sc;
        };
        std::vector<Scored> doors;
        doors.reserve(door_candidates.size());
        for (std::size_t j = 0; j < door_candidates.size(); ++j) {
            const auto& leg = door_legs[j];
            if (!leg) {
                ++d.stats.unreachable;
                continue;
            }
            if (battery - leg->battery_pct < th.reserve_battery_pct) {
                ++d.stats.reserve_rejected;
                continue;
            }
            ++d.candidates_considered;
            doors.push_back(score_door(j, *leg));
        }
        rank(doors);
        // As for chains: re-cost the best few doors with exact legs.
        refine_best(
            doors, config_.refine_best, estimator_, here,
            [&](const Scored& sc) { return snapshot.doors[door_candidates[sc.index]].door.position; },
            [&](const Scored& sc, const TravelCost& leg) {
                return std::optional<Scored>(score_door(sc.index, leg));
            },
            d.stats);
        for (const auto& sc : doors) {
            if (offer_count(d) >= wanted) break;
            const auto& ds = snapshot.doors[door_candidates[sc.index]];
            const auto left = reserve_after(ds.door.position, sc.inputs.battery_pct);
            if (!left || *left < th.reserve_battery_pct) {
                ++d.stats.reserve_rejected;
                continue;
            }
            Offer o;
            o.type = domain::TaskType::kGatherEnvironmentInfo;
            o.goals.push_back(
                Goal{ds.door.id, std::nullopt, ds.door.position, after(now, sc.inputs.travel_s)});
            o.cost = sc.cost;
            o.terms = sc.terms;
            o.inputs = sc.inputs;
            o.inputs.reserve_after_pct = *left;
            add_offer(d, std::move(o));
        }
        if (d.offer) {
            d.kind = DecisionKind::kGather;
            d.reason = absl::StrFormat(
                "%s; gather at door %d, cost %.3f (battery %.3f, time %.3f, possibility %.3f, "
                "is_used %.3f)",
                no_execute, d.offer->goals.front().target_id, d.offer->cost, d.offer->terms.battery,
                d.offer->terms.time, d.offer->terms.possibility, d.offer->terms.is_used);
            return d;
        }
    }

    // 4. Nothing to do. If the reserve was the only obstacle, charging is the useful move.
    if (config_.charge_when_reserve_blocks && d.stats.reserve_rejected > 0) {
        ++d.stats.estimator_batch_calls;
        const auto exact_station_legs = estimator_.estimate_many(here, station_pos);
        return decide_charging(
            now, request, snapshot, model, options, exact_station_legs,
            absl::StrFormat("%s; battery %.1f%% too low for any offer with a %.1f%% reserve",
                            no_execute, battery, th.reserve_battery_pct),
            config_, std::move(d));
    }
    d.kind = DecisionKind::kIdle;
    d.retry_after = config_.idle_retry_after;
    if (chains.next_earliest_start) {
        const auto until =
            std::chrono::ceil<std::chrono::seconds>(*chains.next_earliest_start - now);
        d.retry_after = std::clamp(until, std::chrono::seconds(1), d.retry_after);
    }
    d.reason = absl::StrFormat(
        "%s; %s; idle, retry after %d s", no_execute,
        th.gather_enabled
            ? absl::StrFormat("no door to gather (%d doors, %d excluded or used, all others "
                              "unreachable or breaking the reserve)",
                              snapshot.doors.size(), snapshot.doors.size() - door_candidates.size())
            : std::string("gathering disabled"),
        d.retry_after.count());
    return d;
}

Decision allocate(Timestamp now, const domain::TaskRequest& request,
                  const domain::AllocationSnapshot& snapshot, const domain::CostModel& model,
                  const domain::Building& building, const domain::TravelCostEstimator& estimator,
                  const domain::OpenPossibilityLookup& lookup, const AllocateOptions& options,
                  const AllocatorConfig& config) {
    return Allocator(building, estimator, lookup, config)
        .decide(now, request, snapshot, model, options);
}

}  // namespace roomwise::allocator
