#include "vda5050_bridge/order_plan.hpp"

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "vda5050_bridge/door_actions.hpp"

namespace roomwise::vda5050 {
namespace {

using namespace testing;

TEST(OrderPlan, StartsAtTheVehicleAndEndsAtTheGoal) {
    const auto plan = plan_order(execute_into_room(), start(), options());
    EXPECT_EQ(plan.order_id, "roomwise-42");
    ASSERT_GE(plan.nodes.size(), 3u);
    EXPECT_EQ(plan.nodes.front().node.node_id, "start");
    EXPECT_DOUBLE_EQ(*plan.nodes.front().node.x_m, 8.0);
    EXPECT_EQ(plan.nodes.back().goal_index, 0);
    EXPECT_DOUBLE_EQ(*plan.nodes.back().node.y_m, 5.0);
    for (std::size_t i = 0; i < plan.nodes.size(); ++i)
        EXPECT_EQ(plan.nodes[i].node.sequence_id, 2 * i);
}

TEST(OrderPlan, TheDoorIsANodeWithASenseDoorAction) {
    const auto plan = plan_order(execute_into_room(), start(), options());
    int doors = 0;
    for (const auto& n : plan.nodes) {
        if (n.door_id == 0) continue;
        ++doors;
        EXPECT_EQ(n.door_id, 1);
        ASSERT_EQ(n.node.actions.size(), 1u);
        EXPECT_EQ(sensed_door(n.node.actions[0]), 1);
        EXPECT_TRUE(fails_if_closed(n.node.actions[0]));
        EXPECT_NEAR(*n.node.y_m, 9.2, 1e-6);
    }
    EXPECT_EQ(doors, 1);
    auto no_sensing = options();
    no_sensing.sense_doors = false;
    for (const auto& n : plan_order(execute_into_room(), start(), no_sensing).nodes)
        EXPECT_TRUE(n.node.actions.empty());
}

TEST(OrderPlan, WholeRouteReleasedByDefault) {
    auto plan = plan_order(execute_into_room(), start(), options());
    const auto order = first_order(plan, options(), header());
    EXPECT_EQ(order.order_update_id, 0u);
    ASSERT_EQ(order.edges.size(), order.nodes.size() - 1);
    for (const auto& n : order.nodes) EXPECT_TRUE(n.released);
    for (std::size_t i = 0; i < order.edges.size(); ++i) {
        EXPECT_EQ(order.edges[i].sequence_id, 2 * i + 1);
        EXPECT_EQ(order.edges[i].start_node_id, order.nodes[i].node_id);
        EXPECT_EQ(order.edges[i].end_node_id, order.nodes[i + 1].node_id);
    }
    EXPECT_FALSE(release_more(plan, options(), header()).has_value());
}

TEST(OrderPlan, ChunkedReleaseStitchesAndIncrementsTheUpdateId) {
    auto opts = options();
    opts.release_nodes = 3;
    auto plan = plan_order(execute_into_room(), start(), opts);
    const std::size_t total = plan.nodes.size();
    ASSERT_GE(total, 5u);
    const auto first = first_order(plan, opts, header());
    EXPECT_EQ(first.nodes.size(), total);
    EXPECT_TRUE(first.nodes[2].released);
    EXPECT_FALSE(first.nodes[3].released);
    EXPECT_TRUE(first.edges[1].released);
    EXPECT_FALSE(first.edges[2].released);
    uint32_t update = 0;
    std::string stitch = first.nodes[2].node_id;
    while (auto next = release_more(plan, opts, header())) {
        EXPECT_EQ(next->order_update_id, ++update);
        EXPECT_EQ(next->order_id, "roomwise-42");
        EXPECT_EQ(next->nodes.front().node_id, stitch);  // starts at the last base node
        EXPECT_TRUE(next->nodes.front().released);
        std::size_t released = 0;
        for (const auto& n : next->nodes) released += n.released ? 1 : 0;
        stitch = next->nodes[released - 1].node_id;
    }
    EXPECT_TRUE(plan.fully_released());
    EXPECT_GE(update, 1u);
}

TEST(OrderPlan, ChargingAndGatherEndWithTheirActions) {
    auto charge = execute_into_room(5);
    charge.kind = agent::TaskKind::kCharging;
    charge.station_id = 2;
    charge.goals = {{7, {25.0, 10.0}, std::nullopt, 0}};
    charge.path = {};
    auto plan = plan_order(charge, start(), options());
    ASSERT_EQ(plan.nodes.back().node.actions.size(), 1u);
    EXPECT_EQ(plan.nodes.back().node.actions[0].action_type, "startCharging");

    auto gather = execute_into_room(6);
    gather.kind = agent::TaskKind::kGather;
    gather.door_id = 2;
    gather.goals = {{8, {9.375, 10.0}, std::nullopt, 2}};
    gather.path = {};
    plan = plan_order(gather, start(), options());
    ASSERT_EQ(plan.nodes.back().node.actions.size(), 1u);
    EXPECT_EQ(sensed_door(plan.nodes.back().node.actions[0]), 2);
    EXPECT_FALSE(fails_if_closed(plan.nodes.back().node.actions[0]));
}

}  // namespace
}  // namespace roomwise::vda5050
