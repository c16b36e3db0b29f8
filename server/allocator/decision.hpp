#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "domain/geometry.hpp"
#include "domain/task.hpp"
#include "domain/time.hpp"

namespace roomwise::allocator {

/// What the allocator tells a requesting robot to do (thesis Figure 4.3).
enum class DecisionKind { kCharging, kExecute, kGather, kIdle };

[[nodiscard]] std::string_view to_string(DecisionKind k);

/// One goal of an offer (thesis table 4.3: goal coordinates and timestamp).
struct Goal {
    /// Execute: the task's custom point id; gather: the door id; charging: the station id.
    domain::TargetId target_id = 0;
    /// Execute: the small task this goal belongs to; nullopt for charging and gather goals
    /// (the caller creates those tasks).
    std::optional<domain::TaskId> task_id;
    domain::Point2 position;
    domain::Timestamp expected_arrival{};  ///< now + cumulative estimated travel time
};

/// The weighted terms of an offer's cost; they sum to `Offer::cost`. Terms that do not apply
/// to the offer's equation are 0. See docs/cost-model.md for each term's formula.
struct CostTerms {
    double battery = 0.0;      ///< W_battery * B / n                      (eqs. 3.2, 3.3, 3.4)
    double waiting = 0.0;      ///< W_waiting * max(0, H - waiting_s)      (eq. 3.2)
    double possibility = 0.0;  ///< eq. 3.2: W_p * (1 - prod p); eq. 3.3: W_p * (1 - 4p(1-p))
    double priority = 0.0;     ///< W_priority * (kMaxExecutePriority - priority)  (eq. 3.2)
    double time = 0.0;         ///< eq. 3.3: W_time * (cap - staleness); eq. 3.4: W_time * T_remain
    double is_used = 0.0;      ///< W_is_used * is_used                    (eq. 3.3)

    [[nodiscard]] double sum() const {
        return battery + waiting + possibility + priority + time + is_used;
    }
};

/// The unweighted inputs of an offer's cost, for logs and the dashboard.
struct CostInputs {
    double battery_pct = 0.0;        ///< B: battery over all legs, percent
    int goals = 0;                   ///< n
    double waiting_s = 0.0;          ///< execute: time the first task has waited
    double possibility = 1.0;        ///< execute: product of door possibilities; gather: p
    int priority = 0;                ///< execute: highest priority in the chain
    double staleness_s = 0.0;        ///< gather: now - last_update, capped
    double remaining_s = 0.0;        ///< charging: T_remain
    bool is_used = false;            ///< gather: another robot is heading to the door
    double travel_s = 0.0;           ///< total estimated travel time
    double reserve_after_pct = 0.0;  ///< battery left after the trip and the way to a station
};

/// One candidate the allocator offers: a large execute task, a door to gather or a station.
struct Offer {
    domain::TaskType type = domain::TaskType::kExecute;
    /// Execute: the chain of small task ids in execution order. Empty for charging and gather.
    std::vector<domain::TaskId> task_ids;
    /// The goals in order. Charging and gather offers have exactly one.
    std::vector<Goal> goals;
    double cost = 0.0;
    CostTerms terms;
    CostInputs inputs;
};

/// When the expected-cost policy plans a pending task (Decision::plans).
struct TaskPlan {
    domain::TaskId task_id = 0;
    domain::Timestamp planned_start{};  ///< when its robot should leave (now, or deferred)
    domain::Timestamp eta{};            ///< when it reaches the task's goal
    double p_success = 1.0;             ///< every door of its chain open on arrival
    bool deferred = false;              ///< not offered now: a later start is cheaper
};

/// How many candidates each stage saw, for logs and benchmarks.
struct DecisionStats {
    std::size_t chains = 0;                  ///< eligible large execute tasks formed
    std::size_t ineligible_tasks = 0;        ///< pending tasks not in any eligible chain
    std::size_t unreachable = 0;             ///< candidates with an unreachable leg
    std::size_t above_threshold = 0;         ///< execute candidates with cost >= threshold
    std::size_t reserve_rejected = 0;        ///< candidates that would break the battery reserve
    std::size_t excluded = 0;                ///< candidates removed by AllocateOptions
    std::size_t deferred = 0;                ///< expected policy: chains planned for later
    std::size_t idle_attempt = 0;            ///< 1 when the offer is a deferred chain tried now
    std::size_t fleet_robots = 0;            ///< fleet assignment: other robots it planned with
    std::size_t fleet_yielded = 0;           ///< 1 when the requester gave up its own best chain
    std::size_t estimator_batch_calls = 0;   ///< estimate_many calls
    std::size_t estimator_single_calls = 0;  ///< estimate calls (chain-internal legs)
};

/// The allocator's answer to one task request.
struct Decision {
    DecisionKind kind = DecisionKind::kIdle;
    /// The chosen offer; nullopt exactly when kind == kIdle.
    std::optional<Offer> offer;
    /// The next best offers of the same kind, best first (the caller retries them in order
    /// when claiming `offer` loses a race). Every one satisfies the same rules as `offer`.
    std::vector<Offer> alternatives;
    /// Candidates whose cost was computed (chains, doors or stations).
    std::size_t candidates_considered = 0;
    /// Why this kind was chosen, or why the robot idles, with the values that decided it.
    std::string reason;
    /// Idle only: when the robot should ask again.
    std::chrono::seconds retry_after{0};
    DecisionStats stats;
    /// Expected policy only: the plan of every task of every costed chain (offered now or
    /// deferred), for the task's planned start, ETA and success probability.
    std::vector<TaskPlan> plans;
};

}  // namespace roomwise::allocator
