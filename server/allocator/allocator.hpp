#pragma once

#include <chrono>
#include <cstddef>
#include <unordered_set>
#include <vector>

#include "absl/status/status.h"
#include "allocator/decision.hpp"
#include "allocator/expected_cost.hpp"
#include "domain/building.hpp"
#include "domain/fleet_state.hpp"
#include "domain/open_possibility.hpp"
#include "domain/robot_availability.hpp"
#include "domain/time.hpp"
#include "domain/travel_cost_estimator.hpp"
#include "domain/weights.hpp"

namespace roomwise::allocator {

/// Long-lived settings of the decision that are not run-time weights (those are in
/// domain::CostModel). Immutable; validated once with validate().
struct AllocatorConfig {
    /// Eq. 3.2: waiting longer than this earns no further bonus (seconds, > 0).
    double waiting_horizon_s = 600.0;
    /// Eq. 3.3: staleness cap; a never-measured door counts as this stale (seconds, > 0).
    double door_staleness_cap_s = 4.0 * 3600.0;
    /// Eq. 3.3: doors measured less than this long ago are not offered for gathering
    /// (seconds, >= 0; 0 offers every door).
    double min_door_staleness_s = 600.0;
    /// Doors another robot is heading to are not offered at all (true), or only penalised
    /// by DoorWeights::is_used (false).
    bool skip_used_doors = true;
    /// When nothing could be offered only because of the battery reserve, send the robot to
    /// charge instead of idling (otherwise an idle robot above the charging threshold would
    /// never be offered anything again).
    bool charge_when_reserve_blocks = true;
    /// Candidates are ranked by the estimator's coarse costs; this many of the best are then
    /// re-costed exactly and ranked again (>= 1; docs/cost-model.md).
    std::size_t refine_best = 16;
    /// Idle decisions: ask again after this long (sooner if a task becomes startable sooner).
    std::chrono::seconds idle_retry_after{30};
    /// Arrival uncertainty: a door reached `t` seconds from now is looked up over the window
    /// t +- max(arrival_window_min_s, arrival_window_fraction * t)
    /// (OpenPossibilityLookup::possibility_around; the thesis's table ignores the window).
    double arrival_window_fraction = 0.2;  ///< >= 0
    double arrival_window_min_s = 30.0;    ///< >= 0
    /// How execute chains are costed: the thesis's eq. 3.2 (default) or expected robot seconds
    /// with open windows, deferral and deadlines (docs/cost-model.md, "The expected policy").
    DispatchPolicy policy = DispatchPolicy::kThesis;
    ExpectedCostConfig expected;  ///< used by DispatchPolicy::kExpected
};

/// Half the arrival window of a door reached `eta_s` seconds from now:
/// max(arrival_window_min_s, arrival_window_fraction * eta_s).
[[nodiscard]] domain::Duration arrival_half_width(const AllocatorConfig& config, double eta_s);

/// Checks `config`; the error names the field and its value.
[[nodiscard]] absl::Status validate(const AllocatorConfig& config);

/// Per-call options: what to leave out (e.g. after a claim lost a race) and how many
/// runner-ups to return.
struct AllocateOptions {
    std::unordered_set<domain::TaskId> excluded_tasks;  ///< ends a chain before such a task
    std::unordered_set<domain::DoorId> excluded_doors;
    std::unordered_set<domain::StationId> excluded_stations;
    std::size_t max_alternatives = 3;
    /// The other robots of the fleet and when and where each will next be free, for the
    /// expected policy's fleet assignment (ExpectedCostConfig::fleet; ignored otherwise). The
    /// requester itself, if listed, is left out.
    std::vector<domain::RobotAvailability> other_robots;
};

/// The task allocation of thesis 3.3 / 4.3.1 (Figure 4.3) as a pure function of its inputs:
/// no I/O, no clock; `now` is a parameter. Thread-safe if the referenced estimator and lookup
/// are (decide() is const and keeps no state).
class Allocator {
public:
    /// Keeps references to `building`, `estimator` and `lookup`; they must outlive this.
    /// Precondition: validate(config).ok() (throws std::invalid_argument otherwise).
    Allocator(const domain::Building& building, const domain::TravelCostEstimator& estimator,
              const domain::OpenPossibilityLookup& lookup, AllocatorConfig config = {});

    /// Answers one task request by asking the task kinds (allocator/task_kind.hpp) in the
    /// thesis's priority order, with its fallbacks:
    /// 1. battery_pct < thresholds.charging_battery_pct: charging, lowest eq. 3.4 cost;
    /// 2. else the eligible large execute task with the lowest eq. 3.2 cost below
    ///    execute.threshold that keeps thresholds.reserve_battery_pct;
    /// 3. else (if thresholds.gather_enabled) the door with the lowest eq. 3.3 cost;
    /// 4. else charging if only the reserve blocked an offer (see AllocatorConfig), else idle.
    /// Calls estimator.estimate_many_coarse once from the robot's pose (first goals, doors,
    /// stations), estimate_many again for the refine_best best chains (or doors), estimate()
    /// for chain-internal legs and, for the few best candidates whose reserve is checked, from
    /// their last goal to each station (both cached per pair by the planner).
    [[nodiscard]] Decision decide(domain::Timestamp now, const domain::TaskRequest& request,
                                  const domain::AllocationSnapshot& snapshot,
                                  const domain::CostModel& model,
                                  const AllocateOptions& options = {}) const;

    [[nodiscard]] const AllocatorConfig& config() const { return config_; }

private:
    const domain::Building& building_;
    const domain::TravelCostEstimator& estimator_;
    const domain::OpenPossibilityLookup& lookup_;
    AllocatorConfig config_;
};

/// One-shot form of Allocator::decide.
[[nodiscard]] Decision allocate(domain::Timestamp now, const domain::TaskRequest& request,
                                const domain::AllocationSnapshot& snapshot,
                                const domain::CostModel& model, const domain::Building& building,
                                const domain::TravelCostEstimator& estimator,
                                const domain::OpenPossibilityLookup& lookup,
                                const AllocateOptions& options = {},
                                const AllocatorConfig& config = {});

}  // namespace roomwise::allocator
