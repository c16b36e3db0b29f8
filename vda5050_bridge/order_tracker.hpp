#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "robot_agent/door_sensing.hpp"
#include "robot_agent/task.hpp"
#include "vda5050_bridge/messages.hpp"
#include "vda5050_bridge/order_plan.hpp"

namespace roomwise::vda5050 {

/// What one state message means for the task in flight.
struct TrackStep {
    /// The attempt is over (once): the TaskResult to send.
    std::optional<agent::TaskOutcome> outcome;
    /// The vehicle stopped on a failure but still holds the order: send cancelOrder.
    bool cancel_vehicle_order = false;
    /// The vehicle is close to the end of the released base: send the next order update.
    bool release_more = false;
    /// Door states the order's senseDoor actions reported (measured at the state's timestamp).
    std::vector<agent::DoorObservation> observations;
};

/// Follows one order through the vehicle's states (pure: no clock, no broker). Success: every
/// node traversed and every action FINISHED (a charging task: startCharging FINISHED and the
/// battery at charge_to). Failure: a senseDoor action FAILED ("door closed"), another action
/// FAILED, a FATAL error, the vehicle refusing the order, or cancel() confirmed ("canceled").
class OrderTracker {
public:
    explicit OrderTracker(OrderPlan plan) : plan_(std::move(plan)) {}

    /// Feed one state message of the vehicle.
    [[nodiscard]] TrackStep on_state(const State& state);
    /// The server canceled the task; `action_id` is the cancelOrder sent to the vehicle.
    void cancel(std::string action_id);
    /// The vehicle never took the order (timeout in the adapter): the attempt fails.
    [[nodiscard]] agent::TaskOutcome give_up(const std::string& why);

    [[nodiscard]] OrderPlan& plan() { return plan_; }
    [[nodiscard]] const OrderPlan& plan() const { return plan_; }
    [[nodiscard]] bool accepted() const { return accepted_; }
    [[nodiscard]] bool done() const { return done_; }
    [[nodiscard]] int goals_reached() const { return goals_reached_; }
    /// The task of the goal being driven to (for RobotState.current_task_id).
    [[nodiscard]] int64_t current_task_id() const;

private:
    agent::TaskOutcome finish(bool succeeded, std::string description);
    void count_goals(const State& state);

    OrderPlan plan_;
    bool accepted_ = false;
    bool done_ = false;
    int goals_reached_ = 0;
    std::string cancel_action_id_;
    std::set<std::string>
        reported_actions_;  ///< senseDoor results already turned into observations
};

}  // namespace roomwise::vda5050
