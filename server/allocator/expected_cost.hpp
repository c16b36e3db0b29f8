#pragma once

#include <optional>

#include "allocator/decision.hpp"
#include "allocator/door_outlook.hpp"
#include "allocator/fleet_assignment.hpp"

namespace roomwise::allocator {

/// Which cost the execute kind ranks chains by (docs/cost-model.md).
enum class DispatchPolicy {
    kThesis,    ///< eq. 3.2 with the run-time weights of domain::ExecuteWeights and its threshold
    kExpected,  ///< expected robot seconds with the door outlook (ExpectedCostConfig)
};

[[nodiscard]] std::string_view to_string(DispatchPolicy p);
[[nodiscard]] std::optional<DispatchPolicy> dispatch_policy_from_string(std::string_view s);

/// The expected-cost policy's few weights; every cost is in robot seconds.
struct ExpectedCostConfig {
    OutlookConfig outlook;
    /// What one second of delay of a priority-2 task is worth, in robot seconds (>= 0).
    double delay_value = 1.0;
    /// Each priority level above 2 multiplies the delay value by this (>= 1).
    double priority_factor = 2.0;
    /// Aging: a task that has waited this long has its delay valued twice as much (s, > 0).
    double aging_s = 1800.0;
    /// How long a task passed over now waits for the next robot, roughly (s, >= 0): the rank
    /// of a chain offered now subtracts what that wait would cost (so urgent chains go first).
    double pass_over_s = 600.0;
    /// How a chain offered now is ranked against the others (docs/cost-model.md, "The rank"):
    /// true, its expected cost now less the delay-valued part of its expected cost when started
    /// pass_over_s later (what serving it now saves; the robot time stays, so nearness counts);
    /// false, its expected cost now less only the delay value of pass_over_s. With false, a chain whose doors have no good window within the horizon
    /// carries the horizon-long retry wait in its cost now, ranks last behind every likelier
    /// chain and grows worse with aging: such tasks waited until their door was seen open.
    bool marginal_rank = true;
    /// A chain is at risk of missing a deadline when now + pass_over_s + its travel (+ the
    /// deferral) is later than deadline - deadline_slack_s (s, >= 0). It is then never deferred
    /// and its rank is lowered by deadline_miss_s.
    double deadline_slack_s = 120.0;
    /// What missing a deadline costs, in robot seconds (>= 0).
    double deadline_miss_s = 3600.0;
    /// A retry whose door was last seen closed skips the store's back-off only when the
    /// predictor is confident the door reopens: some sample of its outlook within the horizon
    /// has p >= this (0..1). An uncertain prediction (the 0.5 prior, the occupancy-blind view)
    /// keeps the back-off: without this floor robots went back to closed doors every
    /// observation_hold_s (the fast engine, office, 3 seeds x 3 days: 11.5 failed trips per
    /// completed task against the thesis policy's 2.9; docs/evaluation.md).
    double waive_backoff_min_p = 0.8;
    /// A chain with a door whose open probability at its arrival is below this (0..1) is not
    /// handed out now but deferred until every door reaches it (a door just seen closed, a
    /// room that is shut at this hour); the floor is per door, not on the chain's product; a
    /// chain at risk of missing its deadline has the lower deadline_min_attempt_p instead
    /// (priority alone does not make a trip to a shut door worth it). The occupancy-blind view never defers (p = 0.5).
    double min_attempt_p = 0.1;
    /// Whether the attempt floor (and the idle floor) also hold a chain back for the doors on
    /// the ways to its later goals (true), or there only for a door known closed at the
    /// arrival (p = 0: seen closed within the hold, or shut for the state oracle; false, the
    /// default since the tenth session). A chain's goals before a closed door are
    /// done when its attempt fails there (services::chain_task_outcome), so a shut later room
    /// need not keep the earlier tasks waiting: with the whole chain floored, chains through
    /// several rooms waited until every room reached the floor at once, and on doors whose
    /// states last 10-40 minutes that made the expected policy slower than blind (without
    /// chains it was faster; docs/cost-model.md, "The attempt floor").
    bool floor_whole_chain = false;
    /// Idle attempts: a robot that would get no execute chain (every chain deferred) takes
    /// the best deferred chain whose every door has at least this open probability at its
    /// arrival now (0..1; 0 turns it off). The floor and the deferral weigh a failed trip at
    /// full robot time, but a robot with nothing else to do loses only the trip: on doors
    /// whose states last 10-40 minutes the fleet otherwise idled while tasks waited for a
    /// likely-open window (docs/cost-model.md, "Idle attempts"). Above 0, so that a door just
    /// seen closed (p = 0 for the observation hold) is not tried.
    double idle_min_attempt_p = 0.02;
    /// Gather by value: what one pending task held back behind a door is worth in a gather
    /// trip's eq. 3.3 cost, times the door's open probability at arrival (>= 0; 0, the
    /// default, turns it off: it measured no effect, docs/cost-model.md). 1000 puts any door
    /// that may release a task ahead of every eq. 3.3 cost.
    double gather_release_value = 0.0;
    /// The floor for a chain at risk of missing a deadline that can still be met (0..1): low,
    /// so that it is tried at a small chance, but above 0, so that it is not sent into a door
    /// just seen closed (p = 0 for the observation hold).
    double deadline_min_attempt_p = 0.02;
    /// Fleet-level assignment of the requester's best chains among it and the other robots
    /// soon free (AllocateOptions::other_robots); off by default.
    FleetAssignmentConfig fleet;
};

/// The inputs of one chain's expected cost for one start.
struct ExpectedInputs {
    double travel_s = 0.0;       ///< T: the chain's total travel
    double p_success = 1.0;      ///< P: every door passed open at its arrival (0..1)
    double retry_wait_s = 0.0;   ///< D: after a failure, the wait until the door is likely open
    double start_delay_s = 0.0;  ///< the deferral before the robot leaves (>= 0)
    double delay_value = 1.0;    ///< v: robot seconds per second of delay (delay_value_of)
};

/// v for a chain whose most urgent task has `priority` (2..4, clamped) and whose first task
/// has waited `waiting_s`.
[[nodiscard]] double delay_value_of(int priority, double waiting_s, const ExpectedCostConfig& c);

/// The expected cost of a chain started after `start_delay_s`, in robot seconds:
///   robot time   T + (1 - P) T                      (the trip, and a wasted trip when closed)
///   delay value  v (delay + T + (1 - P)(D + T))     (until the chain is done)
/// As CostTerms: time = T, possibility = (1 - P)(T + v (D + T)), waiting = v (delay + T).
[[nodiscard]] CostTerms expected_execute_cost(const ExpectedInputs& in);

}  // namespace roomwise::allocator
