#include "allocator/execute_kind.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "absl/strings/str_format.h"
#include "allocator/allocator.hpp"
#include "allocator/cost_functions.hpp"

namespace roomwise::allocator {

using domain::Point2;
using domain::TravelCost;

void ExecuteKind::collect(const DecisionContext& ctx, Decision& d, std::vector<Point2>& targets) {
    const bool expected = ctx.config.policy == DispatchPolicy::kExpected;
    if (expected) {
        // Occupancy-blind (no possibility weight): every door equally likely open, and no use
        // of fresh measurements, so the comparison measures the knowledge (issue 18).
        outlook_.emplace(ctx.now, ctx.lookup, ctx.snapshot.doors, ctx.config.expected.outlook,
                         ctx.model.execute.possibility > 0.0);
    }
    // Expected policy: a retry whose door was last seen closed (the likely cause of the
    // failure) waits for the door's predicted reopening instead of the store's back-off, when
    // the predictor is confident it reopens (ExpectedCostConfig::waive_backoff_min_p); other
    // failures (a goal not reached, a lost lease) and uncertain doors keep the back-off.
    std::unordered_set<domain::DoorId> waived_doors;
    if (expected && outlook_->informed()) {
        for (const auto& ds : ctx.snapshot.doors) {
            if (ds.open && !*ds.open &&
                outlook_->max_p(ds.door.id) >= ctx.config.expected.waive_backoff_min_p) {
                waived_doors.insert(ds.door.id);
            }
        }
    }
    const auto waive = [&](const domain::Task& t) {
        if (!t.target_room) return false;
        const auto* door = ctx.building.door_of_room(*t.target_room);
        return door != nullptr && waived_doors.contains(door->id);
    };
    chains_ = form_chains(ctx.now, ctx.snapshot.pending_execute, ctx.snapshot.unfinished_ids,
                          ctx.options.excluded_tasks,
                          waived_doors.empty() ? std::function<bool(const domain::Task&)>()
                                               : std::function<bool(const domain::Task&)>(waive));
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
                                    double depart_s, double duration_s,
                                    std::vector<DoorPass>* passes, int goal) const {
    // Each door is placed along the leg by its share of the straight line from -> door -> to.
    double prod = 1.0;
    for (const domain::DoorId id : ctx.building.doors_between(from, to)) {
        double frac = 0.5;
        if (auto it = door_at_.find(id); it != door_at_.end()) {
            const double a = domain::distance_m(from, it->second);
            const double b = domain::distance_m(it->second, to);
            if (a + b > 0.0) frac = a / (a + b);
        }
        const double eta_s = depart_s + frac * duration_s;
        if (passes) passes->push_back(DoorPass{id, eta_s, goal});
        prod *= outlook_ ? outlook_->p_open(id, after(ctx.now, eta_s), ctx.arrival_half_width(eta_s))
                         : ctx.arrival_possibility(id, eta_s);
    }
    return prod;
}

double ExecuteKind::floor_for(const DecisionContext& ctx, const DoorPass& p, double floor) {
    constexpr double kNotKnownClosed = 1e-9;
    if (p.goal == 0 || ctx.config.expected.floor_whole_chain) return floor;
    return std::min(floor, kNotKnownClosed);
}

void ExecuteKind::count_dropped(std::size_t c, DecisionStats& stats) const {
    const auto it = deferred_.find(c);
    if (it != deferred_.end() && it->second) {
        ++stats.deferred;
    } else {
        ++stats.unreachable;
    }
}

std::unordered_map<domain::DoorId, int> ExecuteKind::held_back() const {
    std::unordered_map<domain::DoorId, int> out;
    for (const auto& [c, doors] : held_by_) {
        const auto it = deferred_.find(c);
        if (it == deferred_.end() || !it->second) continue;
        for (const auto door : doors) out[door] += static_cast<int>(chains_.chain(c).size());
    }
    return out;
}

std::optional<domain::Timestamp> ExecuteKind::next_start() const {
    auto out = chains_.next_earliest_start;
    for (const auto& [c, deferred] : deferred_) {
        if (!deferred) continue;
        const auto at = plans_.at(c).front().planned_start;
        if (!out || at < *out) out = at;
    }
    return out;
}

double ExecuteKind::p_success(const DecisionContext& ctx, std::span<const DoorPass> passes,
                              double delay_s) const {
    double prod = 1.0;
    for (const auto& p : passes) {
        const double eta_s = delay_s + p.eta_s;
        prod *= outlook_->p_open(p.door, after(ctx.now, eta_s), ctx.arrival_half_width(p.eta_s));
    }
    return prod;
}

std::pair<double, bool> ExecuteKind::retry_wait(const DecisionContext& ctx,
                                                std::span<const DoorPass> passes,
                                                double delay_s) const {
    double wait_s = 0.0;
    bool every = true;
    for (const auto& p : passes) {
        const auto arrival = after(ctx.now, delay_s + p.eta_s);
        const auto good = outlook_->next_good(p.door, arrival);
        if (!good) every = false;
        const auto until = good ? *good : std::max(arrival, outlook_->horizon_end());
        wait_s = std::max(wait_s, domain::Seconds(until - arrival).count());
    }
    return {wait_s, every};
}

double ExecuteKind::passed_over_delay_cost(const DecisionContext& ctx,
                                           std::span<const DoorPass> passes, double travel_s,
                                           double delay_s, double v) const {
    const double po = ctx.config.expected.pass_over_s;
    const double p = p_success(ctx, passes, po);
    const double d = retry_wait(ctx, passes, po).first;
    const CostTerms later = expected_execute_cost({travel_s, p, d, delay_s + po, v});
    // Only the delay-valued part: the robot time of a later trip is another robot's (and
    // this robot's nearness is what the rank should keep).
    return later.sum() - later.time - (1.0 - std::clamp(p, 0.0, 1.0)) * std::max(0.0, travel_s);
}

std::optional<Scored> ExecuteKind::score_expected(const DecisionContext& ctx, std::size_t c,
                                                  Scored sc,
                                                  std::span<const DoorPass> passes) const {
    const auto& e = ctx.config.expected;
    const auto& tasks = ctx.snapshot.pending_execute;
    const auto chain = chains_.chain(c);
    const double travel_s = sc.inputs.travel_s;
    const double v = delay_value_of(sc.inputs.priority, sc.inputs.waiting_s, e);
    const double latest_s = latest_start_s(ctx, c, travel_s);

    const double p0 = sc.inputs.possibility;
    const auto [d0, windows_ahead] = retry_wait(ctx, passes, 0.0);
    const CostTerms now_terms = expected_execute_cost({travel_s, p0, d0, 0.0, v});

    // Deferral: leave so that every door is reached inside its next good window (plus the
    // arrival window's half width, so the whole uncertain arrival falls inside it).
    double delay_s = 0.0;
    for (const auto& p : passes) {
        const auto arrival = after(ctx.now, p.eta_s);
        if (const auto good = outlook_->next_good(p.door, arrival); good && *good > arrival) {
            const double margin_s = domain::Seconds(ctx.arrival_half_width(p.eta_s)).count();
            delay_s = std::max(delay_s, domain::Seconds(*good - arrival).count() + margin_s);
        }
    }
    const bool may_defer = delay_s > 0.0 && windows_ahead && delay_s <= latest_s;
    auto plan = [&](double start_s, double p, bool deferred) {
        std::vector<TaskPlan> out;
        out.reserve(chain.size());
        // The chain's goals are reached in order; only the last arrival is known here, so
        // each task's ETA is the chain's start plus the travel up to its goal, by share of
        // the goals (the offer's goals carry exact arrival times).
        for (std::size_t k = 0; k < chain.size(); ++k) {
            const double share = static_cast<double>(k + 1) / static_cast<double>(chain.size());
            out.push_back(TaskPlan{tasks[chain[k]].id, after(ctx.now, start_s),
                                   after(ctx.now, start_s + share * travel_s), p, deferred});
        }
        return out;
    };
    // A door too unlikely open now: wait for the first start at which every door of the
    // chain reaches the floor at its arrival. (Per door, not the chain's product: four doors
    // at the 0.5 prior are worth a try, one shut door is not.) A deadline that cannot wait
    // lowers the floor to deadline_min_attempt_p: tried at a small chance, but not into a door
    // just seen closed, which meets no deadline either. Both the check and the search read the
    // outlook's samples (cached per door and decision: cheap for 1,000 chains), so a chain
    // deferred to a start is not deferred again when that start comes.
    const double floor =
        latest_s < e.pass_over_s ? e.deadline_min_attempt_p : e.min_attempt_p;
    double start_s = 0.0;
    bool found = true;
    // The doors that held the chain back, kept only for gather by value (held_back).
    const bool track = e.gather_release_value > 0.0;
    std::vector<domain::DoorId> below;
    const auto hold = [&below, track](domain::DoorId door) {
        if (track && std::find(below.begin(), below.end(), door) == below.end()) {
            below.push_back(door);
        }
    };
    if (outlook_->informed()) {
        for (int round = 0; round < 4; ++round) {  // a later door may push an earlier one's arrival
            const double before = start_s;
            for (const auto& p : passes) {
                const auto arrival = after(ctx.now, start_s + p.eta_s);
                const auto ok = outlook_->next_at_least(p.door, arrival, floor_for(ctx, p, floor));
                if (!ok) {
                    hold(p.door);
                    found = false;
                    break;
                }
                if (*ok > arrival) hold(p.door);
                start_s += domain::Seconds(*ok - arrival).count();
            }
            if (!found || start_s == before) break;
        }
    }
    if (!below.empty()) {
        held_by_[c] = std::move(below);
    } else if (track) {
        held_by_.erase(c);
    }
    // What offering it now would score (the rank below; also for idle attempts): what doing
    // it now costs, less what passing it over would cost (marginal_rank: its whole expected
    // cost started pass_over_s later; otherwise that delay's value), and less the deadline's
    // price when passing it over would miss the deadline.
    const auto now_scored = [&] {
        Scored out = sc;
        out.terms = now_terms;
        if (e.marginal_rank) {
            out.terms.waiting -= passed_over_delay_cost(ctx, passes, travel_s, 0.0, v);
        } else {
            out.terms.waiting -= v * e.pass_over_s;
        }
        if (latest_s < e.pass_over_s) out.terms.priority = -e.deadline_miss_s;
        out.cost = out.terms.sum();
        return out;
    };
    const auto keep_for_idle = [&] {
        if (!(e.idle_min_attempt_p > 0.0) || !outlook_->informed()) return;
        for (const auto& p : passes) {
            const auto arrival = after(ctx.now, p.eta_s);
            const auto ok =
                outlook_->next_at_least(p.door, arrival, floor_for(ctx, p, e.idle_min_attempt_p));
            if (!ok || *ok > arrival) {
                idle_now_.erase(c);
                return;
            }
        }
        idle_now_[c] = IdleChoice{now_scored(), plan(0.0, p0, false)};
    };
    if (!found || start_s > 0.0) {
        keep_for_idle();
        const double horizon_s = domain::Seconds(outlook_->horizon_end() - ctx.now).count();
        found = found && start_s <= horizon_s;
        plans_[c] = plan(found ? start_s : horizon_s, found ? p_success(ctx, passes, start_s) : p0,
                         true);
        deferred_[c] = true;
        return std::nullopt;
    }
    if (may_defer) {
        const double p1 = p_success(ctx, passes, delay_s);
        const double d1 = retry_wait(ctx, passes, delay_s).first;
        const CostTerms later = expected_execute_cost({travel_s, p1, d1, delay_s, v});
        if (later.sum() < now_terms.sum()) {
            keep_for_idle();
            plans_[c] = plan(delay_s, p1, true);
            deferred_[c] = true;
            return std::nullopt;
        }
    }
    plans_[c] = plan(0.0, p0, false);
    deferred_[c] = false;
    idle_now_.erase(c);
    return now_scored();
}

std::vector<Scored> ExecuteKind::idle_attempts() const {
    std::vector<Scored> out;
    out.reserve(idle_now_.size());
    for (const auto& [c, sc] : idle_now_) {
        const auto it = deferred_.find(c);
        if (it != deferred_.end() && it->second) out.push_back(sc.scored);
    }
    rank(out);
    return out;
}

double ExecuteKind::latest_start_s(const DecisionContext& ctx, std::size_t c,
                                   double travel_s) const {
    const auto& e = ctx.config.expected;
    const auto& tasks = ctx.snapshot.pending_execute;
    std::optional<domain::Timestamp> deadline;
    for (const std::size_t i : chains_.chain(c)) {
        const auto& dl = tasks[i].deadline;
        if (dl && (!deadline || *dl < *deadline)) deadline = dl;
    }
    if (!deadline) return std::numeric_limits<double>::infinity();
    // Latest departure (seconds from now) that still finishes before the deadline's slack.
    const double latest =
        domain::Seconds(*deadline - ctx.now).count() - e.deadline_slack_s - travel_s;
    // A deadline that cannot be met any more (even leaving now arrives after it) is lost: the
    // chain is then treated as one without a deadline. Otherwise it would stay "at risk" for
    // ever, skip the attempt floor and the deferral, and be sent into closed doors again and
    // again.
    if (latest + e.deadline_slack_s < 0.0) return std::numeric_limits<double>::infinity();
    return latest;
}

std::optional<CostInputs> ExecuteKind::chain_inputs(const DecisionContext& ctx, std::size_t c,
                                                    Point2 from, double depart_s,
                                                    const TravelCost& first, DecisionStats& stats,
                                                    std::vector<DoorPass>* passes) const {
    const auto& tasks = ctx.snapshot.pending_execute;
    const auto chain = chains_.chain(c);
    const domain::Task& head = tasks[chain.front()];
    CostInputs in;
    in.goals = static_cast<int>(chain.size());
    in.battery_pct = first.battery_pct;
    in.travel_s = first.duration_s;
    in.possibility = leg_possibility(ctx, from, head.target, depart_s, first.duration_s, passes);
    in.priority = head.priority;
    for (std::size_t k = 1; k < chain.size(); ++k) {
        const domain::Task& prev = tasks[chain[k - 1]];
        const domain::Task& cur = tasks[chain[k]];
        ++stats.estimator_single_calls;
        const auto leg = ctx.estimator.estimate(prev.target, cur.target);
        if (!leg) return std::nullopt;
        in.possibility *= leg_possibility(ctx, prev.target, cur.target, depart_s + in.travel_s,
                                          leg->duration_s, passes, static_cast<int>(k));
        in.battery_pct += leg->battery_pct;
        in.travel_s += leg->duration_s;
        in.priority = std::max(in.priority, cur.priority);
    }
    domain::Timestamp since = head.created_at;
    if (head.earliest_start && *head.earliest_start > since) since = *head.earliest_start;
    in.waiting_s = std::max(0.0, std::chrono::duration<double>(ctx.now - since).count());
    return in;
}

std::optional<Scored> ExecuteKind::score(const DecisionContext& ctx, std::size_t c,
                                         const TravelCost& first, DecisionStats& stats) const {
    std::vector<DoorPass> passes;
    const auto in =
        chain_inputs(ctx, c, ctx.here, 0.0, first, stats, expected() ? &passes : nullptr);
    if (!in) return std::nullopt;
    const domain::Task& head = ctx.snapshot.pending_execute[chains_.chain(c).front()];
    Scored sc{c, 0.0, head.id, execute_cost(*in, ctx.model.execute, ctx.config.waiting_horizon_s),
              *in};
    sc.cost = sc.terms.sum();
    if (expected()) return score_expected(ctx, c, sc, passes);
    return sc;
}

std::optional<double> ExecuteKind::rank_for(const DecisionContext& ctx, std::size_t c,
                                            const domain::RobotAvailability& robot,
                                            const TravelCost& first, DecisionStats& stats) const {
    const auto& e = ctx.config.expected;
    const double delay_s = std::max(0.0, domain::Seconds(robot.free_at - ctx.now).count());
    std::vector<DoorPass> passes;
    const auto in = chain_inputs(ctx, c, robot.position, delay_s, first, stats, &passes);
    if (!in) return std::nullopt;
    const double latest = latest_start_s(ctx, c, in->travel_s);
    const bool meets_deadline_only_now = latest < e.pass_over_s && delay_s <= latest;
    // The same attempt floor as the requester's own chains, at this robot's arrivals: a robot
    // that would find a door (likely) closed does not take the chain; it waits for its door.
    if (outlook_->informed()) {
        const double floor = meets_deadline_only_now ? e.deadline_min_attempt_p : e.min_attempt_p;
        for (const auto& p : passes) {
            const auto arrival = after(ctx.now, p.eta_s);
            const auto ok = outlook_->next_at_least(p.door, arrival, floor_for(ctx, p, floor));
            if (!ok || *ok > arrival) return std::nullopt;
        }
    }
    const double v = delay_value_of(in->priority, in->waiting_s, e);
    const double retry_s = retry_wait(ctx, passes, 0.0).first;  // passes count from now
    const CostTerms terms =
        expected_execute_cost({in->travel_s, in->possibility, retry_s, delay_s, v});
    // As score_expected ranks the requester's chains (passes count from now, the robot's wait
    // included).
    double rank = terms.sum();
    if (e.marginal_rank) {
        rank -= passed_over_delay_cost(ctx, passes, in->travel_s, delay_s, v);
    } else {
        rank -= v * e.pass_over_s;
    }
    if (meets_deadline_only_now) rank -= e.deadline_miss_s;
    return rank;
}

bool ExecuteKind::fleet_active(const DecisionContext& ctx) const {
    return expected() && ctx.config.expected.fleet.enabled && !ctx.options.other_robots.empty();
}

void ExecuteKind::assign_over_fleet(const DecisionContext& ctx, std::vector<Feasible>& feasible,
                                    Decision& d, std::string& note) const {
    const auto& fc = ctx.config.expected.fleet;
    // The other robots free within the horizon, the soonest first (ties by id: deterministic).
    std::vector<const domain::RobotAvailability*> robots;
    for (const auto& r : ctx.options.other_robots) {
        if (r.robot_id == ctx.request.robot_id) continue;
        if (domain::Seconds(r.free_at - ctx.now).count() > fc.horizon_s) continue;
        robots.push_back(&r);
    }
    std::sort(robots.begin(), robots.end(), [](const auto* a, const auto* b) {
        if (a->free_at != b->free_at) return a->free_at < b->free_at;
        return a->robot_id < b->robot_id;
    });
    if (robots.size() > fc.max_robots) robots.resize(fc.max_robots);
    d.stats.fleet_robots = robots.size();
    const std::size_t k_chains = std::min(feasible.size(), fc.max_chains);
    if (robots.empty() || k_chains < 2) return;  // nothing to trade
    const auto& tasks = ctx.snapshot.pending_execute;
    std::vector<double> mine;
    std::vector<Point2> heads;
    for (std::size_t k = 0; k < k_chains; ++k) {
        mine.push_back(feasible[k].scored->cost);
        heads.push_back(tasks[chains_.chain(feasible[k].scored->index).front()].target);
    }
    // The others' first legs: one coarse batch each (coarse costs are never below exact ones,
    // so the requester, costed exactly, keeps a chain on a near-tie).
    std::vector<std::vector<std::optional<double>>> theirs;
    theirs.reserve(robots.size());
    for (const auto* r : robots) {
        ++d.stats.estimator_batch_calls;
        const auto legs = ctx.estimator.estimate_many_coarse(r->position, heads);
        auto& row = theirs.emplace_back(k_chains);
        for (std::size_t k = 0; k < k_chains; ++k) {
            if (legs[k]) row[k] = rank_for(ctx, feasible[k].scored->index, *r, *legs[k], d.stats);
        }
    }
    const auto choice = choose_for_requester(mine, theirs, fc.min_gain_s);
    if (choice.chain == 0) return;
    d.stats.fleet_yielded = 1;
    std::vector<bool> to_other(feasible.size(), false);
    std::string given;
    for (std::size_t r = 0; r < choice.others.size(); ++r) {
        if (!choice.others[r]) continue;
        to_other[*choice.others[r]] = true;
        if (*choice.others[r] == 0) {
            given = absl::StrFormat(" to robot %s (free in %.0f s)", robots[r]->robot_id,
                                    std::max(0.0, domain::Seconds(robots[r]->free_at - ctx.now).count()));
        }
    }
    note = absl::StrFormat(
        "fleet assignment over %d other robot(s): chain at task %d left%s, chain at task %d "
        "taken instead (saves %.0f robot s)",
        robots.size(), feasible.front().scored->tie, given, feasible[choice.chain].scored->tie,
        choice.gain_s);
    // The requester's chain first, then its other chains in rank order, those the assignment
    // gives other robots last (runner-ups for a lost claim race).
    std::vector<Feasible> order;
    order.reserve(feasible.size());
    order.push_back(feasible[choice.chain]);
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t k = 0; k < feasible.size(); ++k) {
            if (k == choice.chain || to_other[k] != (pass == 1)) continue;
            order.push_back(feasible[k]);
        }
    }
    feasible = std::move(order);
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
            count_dropped(c, d.stats);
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
            if (out) {
                first_legs_exact.emplace(sc.index, leg);
            } else {
                count_dropped(sc.index, d.stats);
            }
            return out;
        },
        d.stats);
    d.candidates_considered += scored.size();
    std::erase_if(scored, [&](const Scored& sc) {
        // The threshold is eq. 3.2's; the expected policy defers instead (score_expected).
        if (expected() || sc.cost < ctx.model.execute.threshold) return false;
        ++d.stats.above_threshold;
        return true;
    });
    // Check the reserve lazily, best first, until the winner and the alternatives are found
    // (with the fleet assignment, until its chains are).
    const bool fleet = fleet_active(ctx);
    const std::size_t want =
        fleet ? std::max(ctx.wanted, ctx.config.expected.fleet.max_chains) : ctx.wanted;
    std::vector<Feasible> feasible;
    for (const auto& sc : scored) {
        if (feasible.size() >= want) break;
        const auto chain = chains_.chain(sc.index);
        const auto left = ctx.reserve_after(tasks[chain.back()].target, sc.inputs.battery_pct, d.stats);
        if (!left || *left < th.reserve_battery_pct) {
            ++d.stats.reserve_rejected;
            continue;
        }
        feasible.push_back(Feasible{&sc, *left});
    }
    // Idle attempts: nothing to offer now, so the robot would idle while chains wait for a
    // likely-open window; it tries the best of them whose doors all have a fair chance now.
    std::vector<Scored> idle;
    if (feasible.empty() && expected() && !idle_now_.empty()) {
        idle = idle_attempts();
        for (const auto& sc : idle) {
            if (feasible.size() >= ctx.wanted) break;
            if (ctx.battery_pct - sc.inputs.battery_pct < th.reserve_battery_pct) continue;
            const auto chain = chains_.chain(sc.index);
            const auto left =
                ctx.reserve_after(tasks[chain.back()].target, sc.inputs.battery_pct, d.stats);
            if (!left || *left < th.reserve_battery_pct) continue;
            feasible.push_back(Feasible{&sc, *left});
        }
        if (!feasible.empty()) {
            d.stats.idle_attempt = 1;
            for (const auto& f : feasible) {
                const std::size_t c = f.scored->index;
                plans_[c] = idle_now_.at(c).plan;
                deferred_[c] = false;
            }
        }
    }
    std::string fleet_note;
    if (fleet && d.stats.idle_attempt == 0) assign_over_fleet(ctx, feasible, d, fleet_note);
    for (const auto& f : feasible) {
        if (offer_count(d) >= ctx.wanted) break;
        const Scored& sc = *f.scored;
        const auto chain = chains_.chain(sc.index);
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
        o.inputs.reserve_after_pct = f.reserve_after_pct;
        add_offer(d, std::move(o));
    }
    for (auto& [c, plans] : plans_) d.plans.insert(d.plans.end(), plans.begin(), plans.end());
    std::sort(d.plans.begin(), d.plans.end(),
              [](const TaskPlan& a, const TaskPlan& b) { return a.task_id < b.task_id; });
    if (d.offer) {
        d.reason = absl::StrFormat(
            "%s%sexecute: chain of %d task(s) starting at task %d, cost %.3f < threshold %.3f "
            "(battery %.3f, waiting %.3f, possibility %.3f, priority %.3f), %d chains",
            why_not_before, why_not_before.empty() ? "" : "; ", d.offer->task_ids.size(),
            d.offer->task_ids.front(), d.offer->cost, ctx.model.execute.threshold,
            d.offer->terms.battery, d.offer->terms.waiting, d.offer->terms.possibility,
            d.offer->terms.priority, chains_.size());
        if (!fleet_note.empty()) d.reason += "; " + fleet_note;
        if (d.stats.idle_attempt != 0) {
            d.reason += absl::StrFormat(
                "; idle attempt: every chain was deferred to a likely-open window, this one is "
                "tried now at p=%.3f (>= %.3f at each door)",
                d.offer->inputs.possibility, ctx.config.expected.idle_min_attempt_p);
        }
        return true;
    }
    why_not = absl::StrFormat(
        "no execute task offered (%d chains, %d above threshold %.3f, %d unreachable, %d "
        "breaking the %.1f%% reserve%s)",
        chains_.size(), d.stats.above_threshold, ctx.model.execute.threshold, d.stats.unreachable,
        d.stats.reserve_rejected, th.reserve_battery_pct,
        expected() ? absl::StrFormat(", %d deferred to a likely-open window", d.stats.deferred)
                   : std::string());
    return false;
}

}  // namespace roomwise::allocator
