#pragma once

#include <chrono>

#include "robot_agent/task.hpp"
#include "vda5050_bridge/messages.hpp"
#include "vda5050_bridge/order_plan.hpp"

namespace roomwise::vda5050::testing {

inline domain::Timestamp t0() { return domain::Timestamp{std::chrono::seconds(1'800'000'000)}; }

inline VehicleId vehicle() { return {"uagv", "acme", "sn-1"}; }

inline Header header(uint32_t id = 1) { return Header{id, t0(), vehicle()}; }

/// An execute task into room 1 of the office (door 1 at (3.175, 9.2)) from the corridor.
inline agent::TaskAssignment execute_into_room(int64_t token = 42) {
    agent::TaskAssignment t;
    t.task_ids = {7};
    t.kind = agent::TaskKind::kExecute;
    t.goals = {{7, {3.2, 5.0}, std::nullopt, 1}};
    t.path = {{6.0, 10.0}, {3.175, 10.0}, {3.175, 9.2}, {3.2, 7.0}, {3.2, 5.0}};
    t.attempt_token = token;
    return t;
}

inline OrderOptions options() {
    OrderOptions o;
    o.door_points = {{1, {3.175, 9.2}}, {2, {9.375, 9.2}}};
    return o;
}

inline domain::Pose2 start() { return {8.0, 10.0, 0.0}; }

/// A minimal state of the vehicle for `order_id`, with the remaining node states.
inline State state_of(const std::string& order_id, uint32_t last_seq,
                      std::vector<NodeState> remaining = {}) {
    State s;
    s.header = header();
    s.order_id = order_id;
    s.last_node_id = "n";
    s.last_node_sequence_id = last_seq;
    s.node_states = std::move(remaining);
    s.position = AgvPosition{1, 2, 0, "roomwise", true};
    s.battery_charge_pct = 80;
    return s;
}

}  // namespace roomwise::vda5050::testing
