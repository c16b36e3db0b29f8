#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "domain/geometry.hpp"
#include "robot_agent/task.hpp"
#include "vda5050_bridge/messages.hpp"

namespace roomwise::vda5050 {

/// How TaskGoals become orders for one vehicle.
struct OrderOptions {
    std::string map_id = "roomwise";
    /// Door sensing points of the building (door id -> point), from the server's building.
    std::map<int, domain::Point2> door_points;
    double door_pass_radius_m = 0.75;
    /// Nodes released per order (update); 0 releases the whole route at once. With N > 0 the
    /// rest is sent as horizon and released by order updates as the vehicle advances.
    std::size_t release_nodes = 0;
    /// The vehicle supports the roomwise.senseDoor action (its factsheet lists it; our
    /// simulated vehicle does). Without it doors are plain nodes and a closed door shows up
    /// only as the vehicle's own failure.
    bool sense_doors = true;
};

/// One node of a planned order and what reaching it means for the task.
struct PlannedNode {
    Node node;
    int goal_index = -1;  ///< traversing it completes this goal of the task
    int door_id = 0;      ///< a door node (its senseDoor action, if any, is node.actions[0])
};

/// A TaskGoal turned into the nodes of one VDA 5050 order (orderId per attempt token).
struct OrderPlan {
    agent::TaskAssignment task;
    std::string order_id;
    std::vector<PlannedNode> nodes;  ///< sequenceIds 0, 2, 4, ...; edges in between are odd
    std::size_t released = 0;        ///< nodes [0, released) are base
    uint32_t update_id = 0;          ///< orderUpdateId of the last message built

    /// The node with `sequence_id`, if it is one of ours.
    [[nodiscard]] const PlannedNode* node_by_sequence(uint32_t sequence_id) const;
    /// The action with `action_id` and its node, if ours.
    [[nodiscard]] const PlannedNode* node_of_action(const std::string& action_id) const;
    [[nodiscard]] uint32_t last_sequence_id() const;
    [[nodiscard]] uint32_t last_released_sequence_id() const;
    [[nodiscard]] bool fully_released() const { return released >= nodes.size(); }
};

/// Plan the order of `task` for a vehicle at `start` (its first node: VDA 5050 wants the order
/// to begin where the vehicle is). The route is the agent's (build_route): the planned path cut
/// at each goal, a door node where the route enters a goal's room (with a senseDoor action),
/// a charging task's last node with startCharging, a gather task's with a non-failing senseDoor.
/// The order id is "roomwise-<attempt token>".
[[nodiscard]] OrderPlan plan_order(const agent::TaskAssignment& task, domain::Pose2 start,
                                   const OrderOptions& options);

/// The first order message of `plan` (orderUpdateId 0): all nodes, the first `released` as base.
[[nodiscard]] Order first_order(OrderPlan& plan, const OrderOptions& options, Header header);

/// Release the next chunk and build the order update (orderUpdateId + 1) that starts at the
/// last base node of the previous message (the stitching node). nullopt when all is released.
[[nodiscard]] std::optional<Order> release_more(OrderPlan& plan, const OrderOptions& options,
                                                Header header);

}  // namespace roomwise::vda5050
