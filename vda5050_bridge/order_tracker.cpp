#include "vda5050_bridge/order_tracker.hpp"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "vda5050_bridge/door_actions.hpp"

namespace roomwise::vda5050 {
namespace {

bool refers_to(const VehicleError& e, const std::string& key, const std::string& value) {
    return std::any_of(e.references.begin(), e.references.end(),
                       [&](const Reference& r) { return r.key == key && r.value == value; });
}

const Action* find_action(const PlannedNode& n, const std::string& id) {
    for (const auto& a : n.node.actions) {
        if (a.action_id == id) return &a;
    }
    return nullptr;
}

}  // namespace

agent::TaskOutcome OrderTracker::finish(bool succeeded, std::string description) {
    done_ = true;
    return agent::TaskOutcome{
        plan_.task.task_ids,      plan_.task.kind, succeeded, std::move(description),
        plan_.task.attempt_token, goals_reached_,  {}};
}

agent::TaskOutcome OrderTracker::give_up(const std::string& why) { return finish(false, why); }

void OrderTracker::cancel(std::string action_id) { cancel_action_id_ = std::move(action_id); }

int64_t OrderTracker::current_task_id() const {
    const auto& goals = plan_.task.goals;
    if (goals.empty()) return plan_.task.task_ids.empty() ? 0 : plan_.task.task_ids.front();
    const auto i =
        std::min<std::size_t>(static_cast<std::size_t>(goals_reached_), goals.size() - 1);
    return goals[i].task_id;
}

void OrderTracker::count_goals(const State& state) {
    // A node is traversed when it is no longer in nodeStates and the vehicle got past it.
    std::set<uint32_t> pending;
    for (const auto& n : state.node_states) pending.insert(n.sequence_id);
    for (const auto& n : plan_.nodes) {
        if (n.goal_index < 0 || pending.count(n.node.sequence_id) != 0) continue;
        if (n.node.sequence_id > state.last_node_sequence_id) continue;
        goals_reached_ = std::max(goals_reached_, n.goal_index + 1);
    }
}

TrackStep OrderTracker::on_state(const State& state) {
    TrackStep step;
    if (done_) return step;
    if (state.order_id != plan_.order_id) {
        // Not (yet) ours: the vehicle may still report its previous order. An order or
        // validation error naming our order means it refused it.
        for (const auto& e : state.errors) {
            if (refers_to(e, "orderId", plan_.order_id)) {
                step.outcome =
                    finish(false, absl::StrCat("vehicle refused the order: ", e.error_type,
                                               e.description.empty() ? "" : ": ", e.description));
                return step;
            }
        }
        // The vehicle reports having dropped our order after a cancel (orderId cleared).
        if (accepted_ && !cancel_action_id_.empty()) {
            for (const auto& a : state.action_states) {
                if (a.action_id == cancel_action_id_ && a.status == ActionStatus::kFinished) {
                    step.outcome = finish(false, "canceled");
                    return step;
                }
            }
        }
        return step;
    }
    accepted_ = true;
    count_goals(state);

    std::optional<std::string> failure;
    bool all_finished = true;
    bool charging_started = false;
    for (const auto& as : state.action_states) {
        if (!cancel_action_id_.empty() && as.action_id == cancel_action_id_ &&
            (as.status == ActionStatus::kFinished || as.status == ActionStatus::kFailed)) {
            step.outcome = finish(false, "canceled");
            return step;
        }
        const PlannedNode* node = plan_.node_of_action(as.action_id);
        if (node == nullptr) continue;  // an instant action or another order's
        const Action* action = find_action(*node, as.action_id);
        if (as.status != ActionStatus::kFinished) all_finished = false;
        if (action->action_type == "startCharging" && as.status == ActionStatus::kFinished)
            charging_started = true;
        if (const auto door = sensed_door(*action)) {
            const bool terminal =
                as.status == ActionStatus::kFinished || as.status == ActionStatus::kFailed;
            if (terminal &&
                (as.result_description == "open" || as.result_description == "closed") &&
                reported_actions_.insert(as.action_id).second) {
                step.observations.push_back(
                    {*door, state.header.timestamp, as.result_description == "open"});
            }
            if (as.status == ActionStatus::kFailed && !failure) {
                failure =
                    as.result_description == "closed" || as.result_description.empty()
                        ? std::string("door closed")
                        : absl::StrCat("door ", *door, " not sensed: ", as.result_description);
            }
        } else if (as.status == ActionStatus::kFailed && !failure) {
            failure =
                absl::StrCat("action ", action->action_type, " failed",
                             as.result_description.empty() ? "" : ": ", as.result_description);
        }
    }
    // Actions of ours the vehicle does not list yet count as not finished.
    for (const auto& n : plan_.nodes) {
        for (const auto& a : n.node.actions) {
            const bool listed =
                std::any_of(state.action_states.begin(), state.action_states.end(),
                            [&](const ActionState& s) { return s.action_id == a.action_id; });
            if (!listed) all_finished = false;
        }
    }
    if (!failure) {
        for (const auto& e : state.errors) {
            if (e.level != ErrorLevel::kFatal) continue;
            failure = e.error_type == kDoorClosedError
                          ? std::string("door closed")
                          : absl::StrCat("vehicle error ", e.error_type,
                                         e.description.empty() ? "" : ": ", e.description);
            break;
        }
    }
    if (failure) {
        step.outcome = finish(false, *failure);
        step.cancel_vehicle_order = !state.node_states.empty();
        return step;
    }
    if (!cancel_action_id_.empty()) return step;  // waiting for the cancel's confirmation

    const bool route_done =
        state.node_states.empty() && state.last_node_sequence_id == plan_.last_sequence_id();
    if (route_done && all_finished) {
        if (plan_.task.kind != agent::TaskKind::kCharging) {
            goals_reached_ = static_cast<int>(plan_.task.goals.size());
            step.outcome = finish(true, "succeeded");
        } else if (charging_started && state.battery_charge_pct >= plan_.task.charge_to_pct - 0.5) {
            goals_reached_ = static_cast<int>(plan_.task.goals.size());
            step.outcome = finish(true, "succeeded");
        }
        return step;
    }
    // Release more once the vehicle is one node away from the end of the base.
    if (!plan_.fully_released() && plan_.released >= 2) {
        const uint32_t before_end = plan_.nodes[plan_.released - 2].node.sequence_id;
        if (state.last_node_sequence_id >= before_end) step.release_more = true;
    }
    return step;
}

}  // namespace roomwise::vda5050
