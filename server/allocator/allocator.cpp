#include "allocator/allocator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "allocator/charging_kind.hpp"
#include "allocator/decision_context.hpp"
#include "allocator/execute_kind.hpp"
#include "allocator/gather_kind.hpp"

namespace roomwise::allocator {

using domain::Point2;
using domain::Timestamp;
using domain::TravelCost;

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
    const auto& e = c.expected;
    const auto bad = [](double v, double lo) { return !(v >= lo) || !std::isfinite(v); };
    if (bad(e.outlook.horizon_s, 1e-9) || bad(e.outlook.step_s, 1e-9) ||
        e.outlook.step_s > e.outlook.horizon_s) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator expected.outlook horizon_s and step_s must be positive with step <= "
            "horizon, got %g and %g",
            e.outlook.horizon_s, e.outlook.step_s));
    }
    if (bad(e.outlook.good_p, 0.0) || e.outlook.good_p > 1.0) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator expected.outlook good_p must be in 0..1, got %g", e.outlook.good_p));
    }
    if (bad(e.waive_backoff_min_p, 0.0) || e.waive_backoff_min_p > 1.0) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator expected waive_backoff_min_p must be in 0..1, got %g",
            e.waive_backoff_min_p));
    }
    if (bad(e.min_attempt_p, 0.0) || e.min_attempt_p > 1.0 || bad(e.deadline_min_attempt_p, 0.0) ||
        e.deadline_min_attempt_p > 1.0) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator expected min_attempt_p and deadline_min_attempt_p must be in 0..1, got %g "
            "and %g",
            e.min_attempt_p, e.deadline_min_attempt_p));
    }
    if (bad(e.idle_min_attempt_p, 0.0) || e.idle_min_attempt_p > 1.0) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator expected idle_min_attempt_p must be in 0..1 (0 = off), got %g",
            e.idle_min_attempt_p));
    }
    if (bad(e.outlook.observation_hold_s, 0.0) || bad(e.delay_value, 0.0) ||
        bad(e.priority_factor, 1.0) || bad(e.aging_s, 1e-9) || bad(e.pass_over_s, 0.0) ||
        bad(e.deadline_slack_s, 0.0) || bad(e.deadline_miss_s, 0.0) ||
        bad(e.gather_release_value, 0.0)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator expected weights out of range: observation_hold_s %g (>= 0), delay_value "
            "%g (>= 0), priority_factor %g (>= 1), aging_s %g (> 0), pass_over_s %g (>= 0), "
            "deadline_slack_s %g (>= 0), deadline_miss_s %g (>= 0), gather_release_value %g (>= 0)",
            e.outlook.observation_hold_s, e.delay_value, e.priority_factor, e.aging_s,
            e.pass_over_s, e.deadline_slack_s, e.deadline_miss_s, e.gather_release_value));
    }
    if (e.fleet.max_chains < 1 || bad(e.fleet.horizon_s, 0.0) || bad(e.fleet.min_gain_s, 0.0)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator expected.fleet out of range: max_chains %d (>= 1), horizon_s %g (>= 0), "
            "min_gain_s %g (>= 0)",
            e.fleet.max_chains, e.fleet.horizon_s, e.fleet.min_gain_s));
    }
    if (c.idle_retry_after.count() <= 0) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "allocator idle_retry_after must be positive, got %d s", c.idle_retry_after.count()));
    }
    return absl::OkStatus();
}

Allocator::Allocator(const domain::Building& building, const domain::TravelCostEstimator& estimator,
                     const domain::OpenPossibilityLookup& lookup, AllocatorConfig config)
    : building_(building), estimator_(estimator), lookup_(lookup), config_(config) {
    if (auto s = validate(config_); !s.ok()) throw std::invalid_argument(std::string(s.message()));
}

namespace {

/// A kind's answer when it was asked last and found nothing: the robot idles.
Decision idle(Decision d, std::string reason, std::chrono::seconds retry_after) {
    d.kind = DecisionKind::kIdle;
    d.offer.reset();
    d.alternatives.clear();
    d.reason = std::move(reason);
    d.retry_after = retry_after;
    return d;
}

}  // namespace

Decision Allocator::decide(Timestamp now, const domain::TaskRequest& request,
                           const domain::AllocationSnapshot& snapshot,
                           const domain::CostModel& model, const AllocateOptions& options) const {
    std::vector<Point2> station_pos;
    station_pos.reserve(snapshot.stations.size());
    for (const auto& s : snapshot.stations) station_pos.push_back(s.station.position);
    const DecisionContext ctx{now,        request,  snapshot,   model,
                              options,    config_,  building_,  estimator_,
                              lookup_,    station_pos, request.pose.position(),
                              request.battery_pct, 1 + options.max_alternatives};
    const auto& th = model.thresholds;
    Decision d;
    std::string why_not;

    // 1. Charging, strictly below the threshold (thesis 4.3.1 step 1).
    if (ctx.battery_pct < th.charging_battery_pct) {
        const auto why = absl::StrFormat("battery %.1f%% below %.1f%%", ctx.battery_pct,
                                         th.charging_battery_pct);
        ChargingKind charging;
        if (charging.offer(ctx, {}, why, d, why_not)) {
            d.kind = charging.decision_kind();
            return d;
        }
        return idle(std::move(d), why_not, config_.idle_retry_after);
    }

    // 2., 3. The work kinds in priority order: execute, then gather. Their candidates' first
    // legs are priced in one coarse batch from the robot (one search for all kinds).
    ExecuteKind execute;
    // Gather by value (on only with a positive gather_release_value): filled between the
    // kinds' offers, execute's deferrals value the gather trips.
    const bool gather_by_value = config_.policy == DispatchPolicy::kExpected &&
                                 config_.expected.gather_release_value > 0.0;
    std::unordered_map<domain::DoorId, int> held_back;
    GatherKind gather(gather_by_value ? &held_back : nullptr);
    const std::array<TaskKind*, 2> kinds{&execute, &gather};
    std::vector<Point2> targets;
    std::array<std::size_t, kinds.size() + 1> begin{};
    for (std::size_t k = 0; k < kinds.size(); ++k) {
        kinds[k]->collect(ctx, d, targets);
        begin[k + 1] = targets.size();
    }
    ++d.stats.estimator_batch_calls;
    const auto legs = estimator_.estimate_many_coarse(ctx.here, targets);
    std::vector<std::string> why_nots;
    std::string before;
    for (std::size_t k = 0; k < kinds.size(); ++k) {
        const std::span<const std::optional<TravelCost>> mine(legs.data() + begin[k],
                                                              begin[k + 1] - begin[k]);
        if (gather_by_value && kinds[k] == &gather) held_back = execute.held_back();
        if (kinds[k]->offer(ctx, mine, before, d, why_not)) {
            d.kind = kinds[k]->decision_kind();
            return d;
        }
        why_nots.push_back(why_not);
        before = why_nots.front();  // later kinds explain themselves after the first's refusal
    }

    // 4. Nothing to do. If the reserve was the only obstacle, charging is the useful move.
    if (config_.charge_when_reserve_blocks && d.stats.reserve_rejected > 0) {
        const auto why = absl::StrFormat("%s; battery %.1f%% too low for any offer with a %.1f%% reserve",
                                         why_nots.front(), ctx.battery_pct, th.reserve_battery_pct);
        ChargingKind charging;
        if (charging.offer(ctx, {}, why, d, why_not)) {
            d.kind = charging.decision_kind();
            return d;
        }
        return idle(std::move(d), why_not, config_.idle_retry_after);
    }
    auto retry_after = config_.idle_retry_after;
    for (const TaskKind* kind : kinds) {
        if (const auto at = kind->next_start()) {
            const auto until = std::chrono::ceil<std::chrono::seconds>(*at - now);
            retry_after = std::min(retry_after, std::clamp(until, std::chrono::seconds(1),
                                                           config_.idle_retry_after));
        }
    }
    return idle(std::move(d),
                absl::StrFormat("%s; idle, retry after %d s", absl::StrJoin(why_nots, "; "),
                                retry_after.count()),
                retry_after);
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
