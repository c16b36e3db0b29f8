#include "vda5050_bridge/order_plan.hpp"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "robot_agent/robot_core.hpp"
#include "vda5050_bridge/door_actions.hpp"

namespace roomwise::vda5050 {
namespace {

Node make_node(std::string id, uint32_t seq, domain::Point2 p, const std::string& map_id) {
    Node n;
    n.node_id = std::move(id);
    n.sequence_id = seq;
    n.x_m = p.x_m;
    n.y_m = p.y_m;
    n.map_id = map_id;
    return n;
}

// The message of nodes [from, plan.nodes.size()) with the edges between them.
Order build(const OrderPlan& plan, std::size_t from, Header header) {
    Order o;
    o.header = std::move(header);
    o.order_id = plan.order_id;
    o.order_update_id = plan.update_id;
    for (std::size_t i = from; i < plan.nodes.size(); ++i) {
        Node n = plan.nodes[i].node;
        n.released = i < plan.released;
        o.nodes.push_back(std::move(n));
        if (i == from) continue;
        const auto& a = plan.nodes[i - 1].node;
        const auto& b = plan.nodes[i].node;
        Edge e;
        e.sequence_id = b.sequence_id - 1;
        e.edge_id = absl::StrCat("e", e.sequence_id);
        e.start_node_id = a.node_id;
        e.end_node_id = b.node_id;
        e.released = i < plan.released;
        o.edges.push_back(std::move(e));
    }
    return o;
}

std::size_t chunk(const OrderOptions& options, std::size_t total) {
    return options.release_nodes == 0 ? total : std::max<std::size_t>(options.release_nodes, 2);
}

}  // namespace

const PlannedNode* OrderPlan::node_by_sequence(uint32_t sequence_id) const {
    for (const auto& n : nodes) {
        if (n.node.sequence_id == sequence_id) return &n;
    }
    return nullptr;
}

const PlannedNode* OrderPlan::node_of_action(const std::string& action_id) const {
    for (const auto& n : nodes) {
        for (const auto& a : n.node.actions) {
            if (a.action_id == action_id) return &n;
        }
    }
    return nullptr;
}

uint32_t OrderPlan::last_sequence_id() const {
    return nodes.empty() ? 0 : nodes.back().node.sequence_id;
}

uint32_t OrderPlan::last_released_sequence_id() const {
    if (nodes.empty() || released == 0) return 0;
    return nodes[std::min(released, nodes.size()) - 1].node.sequence_id;
}

OrderPlan plan_order(const agent::TaskAssignment& task, domain::Pose2 start,
                     const OrderOptions& options) {
    OrderPlan plan;
    plan.task = task;
    plan.order_id = absl::StrCat("roomwise-", task.attempt_token);
    const auto route =
        agent::build_route(task, start, options.door_points, options.door_pass_radius_m);
    uint32_t seq = 0;
    PlannedNode first{make_node("start", seq, start.position(), options.map_id), -1, 0};
    first.node.theta_rad = start.yaw_rad;
    plan.nodes.push_back(std::move(first));
    for (const auto& r : route) {
        seq += 2;
        std::string id;
        if (r.goal_index >= 0) {
            const auto& goal = task.goals[static_cast<std::size_t>(r.goal_index)];
            id = absl::StrCat("goal-", goal.task_id != 0 ? goal.task_id : r.goal_index, "-s", seq);
        } else if (r.door_check != 0) {
            id = absl::StrCat("door-", r.door_check, "-s", seq);
        } else {
            id = absl::StrCat("wp-s", seq);
        }
        PlannedNode n{make_node(id, seq, r.point, options.map_id), r.goal_index, r.door_check};
        if (r.door_check != 0 && options.sense_doors) {
            n.node.actions.push_back(sense_door_action(
                absl::StrCat(plan.order_id, "-door", r.door_check, "-s", seq), r.door_check, true));
        }
        plan.nodes.push_back(std::move(n));
    }
    // What happens at the end of the route, by task kind.
    auto& last = plan.nodes.back();
    if (task.kind == agent::TaskKind::kCharging) {
        last.node.actions.push_back(Action{"startCharging",
                                           absl::StrCat(plan.order_id, "-charge"),
                                           BlockingType::kHard,
                                           {},
                                           absl::StrCat("charge at station ", task.station_id)});
    } else if (task.kind == agent::TaskKind::kGather && options.sense_doors) {
        const int door =
            task.door_id != 0 ? task.door_id : (task.goals.empty() ? 0 : task.goals.back().door_id);
        if (door != 0)
            last.node.actions.push_back(
                sense_door_action(absl::StrCat(plan.order_id, "-gather"), door, false));
    }
    return plan;
}

Order first_order(OrderPlan& plan, const OrderOptions& options, Header header) {
    plan.update_id = 0;
    plan.released = std::min(chunk(options, plan.nodes.size()), plan.nodes.size());
    return build(plan, 0, std::move(header));
}

std::optional<Order> release_more(OrderPlan& plan, const OrderOptions& options, Header header) {
    if (plan.fully_released()) return std::nullopt;
    const std::size_t stitch = plan.released - 1;
    // The stitching node counts again: a chunk of N releases N - 1 new nodes.
    plan.released =
        std::min(plan.released + chunk(options, plan.nodes.size()) - 1, plan.nodes.size());
    ++plan.update_id;
    return build(plan, stitch, std::move(header));
}

}  // namespace roomwise::vda5050
