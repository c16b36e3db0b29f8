#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>
#include <unordered_map>

#include "allocator/chains.hpp"
#include "allocator/door_outlook.hpp"
#include "allocator/fleet_assignment.hpp"
#include "allocator/ranking.hpp"
#include "allocator/task_kind.hpp"
#include "domain/robot_availability.hpp"

namespace roomwise::allocator {

/// Large execute tasks (thesis 3.3.1, eq. 3.2): the eligible chains of pending execute tasks,
/// costed with their door possibilities at arrival, offered below execute.threshold when the
/// whole trip and the way to a station keep the battery reserve. With
/// DispatchPolicy::kExpected the chains are costed in expected robot seconds over the door
/// outlook instead, a chain whose later start is cheaper is deferred (TaskPlan), and no
/// threshold applies (docs/cost-model.md, "The expected policy").
class ExecuteKind final : public TaskKind {
public:
    [[nodiscard]] DecisionKind decision_kind() const override { return DecisionKind::kExecute; }
    void collect(const DecisionContext& ctx, Decision& d,
                 std::vector<domain::Point2>& targets) override;
    bool offer(const DecisionContext& ctx, std::span<const std::optional<domain::TravelCost>> legs,
               const std::string& why_not_before, Decision& d, std::string& why_not) override;
    [[nodiscard]] std::optional<domain::Timestamp> next_start() const override;

    /// Expected policy, after offer(): per door, how many pending tasks wait behind it in
    /// chains deferred because that door is below the attempt floor at their arrival; what a
    /// look at the door may release (GatherKind values gather trips by it). Empty under the
    /// thesis policy, for the occupancy-blind view and while gather_release_value is 0 (off:
    /// nothing is recorded on the decision's hot path).
    [[nodiscard]] std::unordered_map<domain::DoorId, int> held_back() const;

private:
    /// A door the chain passes and when (seconds after departure) the robot reaches it.
    struct DoorPass {
        domain::DoorId door = 0;
        double eta_s = 0.0;
        int goal = 0;  ///< whose leg: 0 for the way to the chain's first goal
    };
    /// Product of the open possibilities of the doors the leg from -> to passes, each looked
    /// up when the robot is expected there (departure `depart_s` after now).
    /// `passes`, if given, collects the doors and their arrival offsets.
    [[nodiscard]] double leg_possibility(const DecisionContext& ctx, domain::Point2 from,
                                         domain::Point2 to, double depart_s, double duration_s,
                                         std::vector<DoorPass>* passes, int goal = 0) const;
    /// The attempt floor for door pass `p` when the chain's first goal has `floor`: the same
    /// on the way to the first goal (and everywhere with floor_whole_chain); on the ways to
    /// later goals only "not known closed" (p > 0: not seen closed within the hold, not shut
    /// by the state oracle).
    [[nodiscard]] static double floor_for(const DecisionContext& ctx, const DoorPass& p,
                                          double floor);
    /// The product of the doors' open probabilities when the chain leaves `delay_s` from now.
    [[nodiscard]] double p_success(const DecisionContext& ctx, std::span<const DoorPass> passes,
                                   double delay_s) const;
    /// After a failure with departure `delay_s` from now: the longest wait, over the doors
    /// passed, until the door is next in a good window (the horizon's end if never), and
    /// whether every door has such a window.
    [[nodiscard]] std::pair<double, bool> retry_wait(const DecisionContext& ctx,
                                                     std::span<const DoorPass> passes,
                                                     double delay_s) const;
    /// The expected policy's score of chain `c` (inputs from the thesis path), or a deferral:
    /// then the chain's plan is kept and nullopt returned.
    [[nodiscard]] std::optional<Scored> score_expected(const DecisionContext& ctx, std::size_t c,
                                                       Scored sc,
                                                       std::span<const DoorPass> passes) const;
    /// marginal_rank: the delay-valued part of the chain's expected cost when it is started
    /// pass_over_s later (after `delay_s` already), for a trip of `travel_s` at delay value
    /// `v`: v (delay + pass_over + T) + (1 - P) v (D + T), P and D at that later start.
    [[nodiscard]] double passed_over_delay_cost(const DecisionContext& ctx,
                                                std::span<const DoorPass> passes,
                                                double travel_s, double delay_s, double v) const;
    /// Counts a chain score() dropped: deferred, or a later leg unreachable.
    void count_dropped(std::size_t c, DecisionStats& stats) const;
    [[nodiscard]] bool expected() const { return outlook_.has_value(); }
    /// Chain `c`'s inputs and cost with first leg `first`; nullopt when a later leg is
    /// unreachable.
    [[nodiscard]] std::optional<Scored> score(const DecisionContext& ctx, std::size_t c,
                                              const domain::TravelCost& first,
                                              DecisionStats& stats) const;
    /// Chain `c`'s unweighted inputs for a robot leaving `from` `depart_s` seconds from now with
    /// first leg `first` (travel_s excludes the wait; each door is looked up at its arrival);
    /// `passes`, if given, collects the doors with their arrivals counted from now. nullopt
    /// when a later leg is unreachable.
    [[nodiscard]] std::optional<CostInputs> chain_inputs(const DecisionContext& ctx, std::size_t c,
                                                         domain::Point2 from, double depart_s,
                                                         const domain::TravelCost& first,
                                                         DecisionStats& stats,
                                                         std::vector<DoorPass>* passes) const;
    /// Expected policy: the latest departure (seconds from now) at which chain `c`, of travel
    /// `travel_s`, still meets its earliest deadline less deadline_slack_s; +infinity without
    /// a deadline, or when the deadline cannot be met any more (it is then ignored).
    [[nodiscard]] double latest_start_s(const DecisionContext& ctx, std::size_t c,
                                        double travel_s) const;
    /// Fleet assignment: another robot's rank of chain `c` in the requester's units (as
    /// score_expected ranks a chain offered now, with the robot's wait until it is free as
    /// delay), its first leg `first`; nullopt when it cannot take it (a leg unreachable, or a
    /// door below the attempt floor at its arrival).
    [[nodiscard]] std::optional<double> rank_for(const DecisionContext& ctx, std::size_t c,
                                                 const domain::RobotAvailability& robot,
                                                 const domain::TravelCost& first,
                                                 DecisionStats& stats) const;
    /// A chain that passed every check, and the battery it leaves at the nearest station.
    struct Feasible {
        const Scored* scored = nullptr;
        double reserve_after_pct = 0.0;
    };
    /// Fleet assignment: the requester's first `max_chains` feasible chains are assigned among
    /// it and the other robots soon free (FleetAssignmentConfig); when the requester gets
    /// another chain than its best, that chain moves to the front and the chains assigned to
    /// other robots to the back. Explains itself in `note`.
    void assign_over_fleet(const DecisionContext& ctx, std::vector<Feasible>& feasible,
                           Decision& d, std::string& note) const;
    [[nodiscard]] bool fleet_active(const DecisionContext& ctx) const;

    ChainSet chains_;
    std::optional<DoorOutlook> outlook_;  ///< set for DispatchPolicy::kExpected
    /// Expected policy: each costed chain's plan, by chain index (the latest costing wins).
    mutable std::unordered_map<std::size_t, std::vector<TaskPlan>> plans_;
    mutable std::unordered_map<std::size_t, bool> deferred_;
    /// Expected policy: the doors below the floor that deferred chain `c` (latest costing wins).
    mutable std::unordered_map<std::size_t, std::vector<domain::DoorId>> held_by_;
    /// Expected policy with idle attempts: each deferred chain whose doors all reach
    /// idle_min_attempt_p at their arrival now, scored as if offered now (latest costing wins).
    struct IdleChoice {
        Scored scored;
        std::vector<TaskPlan> plan;  ///< its plan when it leaves now
    };
    mutable std::unordered_map<std::size_t, IdleChoice> idle_now_;
    /// Idle attempts: the deferred chains tried now when nothing else is offered, best first.
    [[nodiscard]] std::vector<Scored> idle_attempts() const;
    std::unordered_map<domain::DoorId, domain::Point2> door_at_;
};

}  // namespace roomwise::allocator
