#include "vda5050_bridge/order_tracker.hpp"

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "vda5050_bridge/door_actions.hpp"

namespace roomwise::vda5050 {
namespace {

using namespace testing;

/// The node states still ahead of node index `from` of `plan`.
std::vector<NodeState> ahead(const OrderPlan& plan, std::size_t from) {
    std::vector<NodeState> out;
    for (std::size_t i = from; i < plan.nodes.size(); ++i) {
        out.push_back({plan.nodes[i].node.node_id, plan.nodes[i].node.sequence_id, true});
    }
    return out;
}

std::vector<ActionState> actions_of(const OrderPlan& plan, ActionStatus status,
                                    const std::string& result = "") {
    std::vector<ActionState> out;
    for (const auto& n : plan.nodes) {
        for (const auto& a : n.node.actions)
            out.push_back({a.action_id, a.action_type, status, result});
    }
    return out;
}

std::size_t door_index(const OrderPlan& plan) {
    for (std::size_t i = 0; i < plan.nodes.size(); ++i) {
        if (plan.nodes[i].door_id != 0) return i;
    }
    return 0;
}

class Tracker : public ::testing::Test {
protected:
    Tracker() : tracker_(plan_order(execute_into_room(), start(), options())) {}
    const OrderPlan& plan() { return tracker_.plan(); }
    OrderTracker tracker_;
};

TEST_F(Tracker, IgnoresStatesOfAnotherOrder) {
    const auto step = tracker_.on_state(state_of("old-order", 0));
    EXPECT_FALSE(step.outcome);
    EXPECT_FALSE(tracker_.accepted());
}

TEST_F(Tracker, SucceedsWhenEveryNodeIsTraversedAndActionsFinished) {
    auto s = state_of(plan().order_id, 0, ahead(plan(), 1));
    s.action_states = actions_of(plan(), ActionStatus::kWaiting);
    EXPECT_FALSE(tracker_.on_state(s).outcome);
    EXPECT_TRUE(tracker_.accepted());

    // Past the door: its action reported the door open -> an observation, once.
    const auto d = door_index(plan());
    s = state_of(plan().order_id, plan().nodes[d].node.sequence_id, ahead(plan(), d + 1));
    s.action_states = actions_of(plan(), ActionStatus::kFinished, "open");
    auto step = tracker_.on_state(s);
    EXPECT_FALSE(step.outcome);
    ASSERT_EQ(step.observations.size(), 1u);
    EXPECT_EQ(step.observations[0].door_id, 1);
    EXPECT_TRUE(step.observations[0].open);
    EXPECT_TRUE(tracker_.on_state(s).observations.empty());

    s = state_of(plan().order_id, plan().last_sequence_id(), {});
    s.action_states = actions_of(plan(), ActionStatus::kFinished, "open");
    step = tracker_.on_state(s);
    ASSERT_TRUE(step.outcome);
    EXPECT_TRUE(step.outcome->succeeded);
    EXPECT_EQ(step.outcome->attempt_token, 42);
    EXPECT_EQ(step.outcome->goals_reached, 1);
    EXPECT_EQ(step.outcome->task_ids, std::vector<int64_t>{7});
    EXPECT_TRUE(tracker_.done());
    EXPECT_FALSE(tracker_.on_state(s).outcome);  // once
}

TEST_F(Tracker, ADoorClosedFailsTheAttemptWithAMeasurement) {
    const auto d = door_index(plan());
    auto s = state_of(plan().order_id, plan().nodes[d].node.sequence_id, ahead(plan(), d + 1));
    s.action_states = actions_of(plan(), ActionStatus::kFailed, "closed");
    s.errors = {{kDoorClosedError,
                 ErrorLevel::kFatal,
                 "door 1 is closed",
                 {{"nodeId", plan().nodes[d].node.node_id}}}};
    const auto step = tracker_.on_state(s);
    ASSERT_TRUE(step.outcome);
    EXPECT_FALSE(step.outcome->succeeded);
    EXPECT_EQ(step.outcome->description, "door closed");
    EXPECT_EQ(step.outcome->goals_reached, 0);
    EXPECT_TRUE(step.cancel_vehicle_order);
    ASSERT_EQ(step.observations.size(), 1u);
    EXPECT_FALSE(step.observations[0].open);
    EXPECT_EQ(step.observations[0].measured_at, t0());
}

TEST_F(Tracker, AFatalErrorFailsTheAttempt) {
    auto s = state_of(plan().order_id, 0, ahead(plan(), 1));
    s.errors = {{"obstacle", ErrorLevel::kFatal, "blocked for 60 s", {}}};
    const auto step = tracker_.on_state(s);
    ASSERT_TRUE(step.outcome);
    EXPECT_EQ(step.outcome->description, "vehicle error obstacle: blocked for 60 s");
    s.errors[0].level = ErrorLevel::kWarning;
    OrderTracker other(plan_order(execute_into_room(), start(), options()));
    EXPECT_FALSE(other.on_state(s).outcome);
}

TEST_F(Tracker, ARefusedOrderFails) {
    auto s = state_of("", 0);
    s.errors = {
        {"validationError", ErrorLevel::kWarning, "unknown map", {{"orderId", plan().order_id}}}};
    const auto step = tracker_.on_state(s);
    ASSERT_TRUE(step.outcome);
    EXPECT_EQ(step.outcome->description, "vehicle refused the order: validationError: unknown map");
}

TEST_F(Tracker, CancelIsConfirmedByTheVehicle) {
    auto s = state_of(plan().order_id, 0, ahead(plan(), 1));
    EXPECT_FALSE(tracker_.on_state(s).outcome);
    tracker_.cancel("cancel-1");
    s.action_states = {{"cancel-1", "cancelOrder", ActionStatus::kRunning, ""}};
    EXPECT_FALSE(tracker_.on_state(s).outcome);
    auto done = state_of("", 0);
    done.action_states = {{"cancel-1", "cancelOrder", ActionStatus::kFinished, ""}};
    const auto step = tracker_.on_state(done);
    ASSERT_TRUE(step.outcome);
    EXPECT_EQ(step.outcome->description, "canceled");
}

TEST(TrackerChain, GoalsReachedCountsTraversedGoalNodes) {
    auto task = execute_into_room(9);
    task.task_ids = {7, 8};
    task.goals = {{7, {3.2, 5.0}, std::nullopt, 1}, {8, {9.4, 5.0}, std::nullopt, 2}};
    task.path = {};
    OrderTracker tracker(plan_order(task, start(), options()));
    const auto& plan = tracker.plan();
    std::size_t first_goal = 0;
    for (std::size_t i = 0; i < plan.nodes.size(); ++i) {
        if (plan.nodes[i].goal_index == 0) first_goal = i;
    }
    auto s = state_of(plan.order_id, plan.nodes[first_goal].node.sequence_id,
                      ahead(plan, first_goal + 1));
    EXPECT_FALSE(tracker.on_state(s).outcome);
    EXPECT_EQ(tracker.goals_reached(), 1);
    EXPECT_EQ(tracker.current_task_id(), 8);
    s.errors = {{kDoorClosedError, ErrorLevel::kFatal, "", {}}};
    const auto step = tracker.on_state(s);
    ASSERT_TRUE(step.outcome);
    EXPECT_EQ(step.outcome->goals_reached, 1);
    EXPECT_EQ(step.outcome->description, "door closed");
}

TEST(TrackerRelease, AsksForMoreNearTheEndOfTheBase) {
    auto opts = options();
    opts.release_nodes = 3;
    auto plan = plan_order(execute_into_room(), start(), opts);
    (void)first_order(plan, opts, header());
    OrderTracker tracker(std::move(plan));
    const auto& p = tracker.plan();
    auto s = state_of(p.order_id, 0, ahead(p, 1));
    EXPECT_FALSE(tracker.on_state(s).release_more);
    s = state_of(p.order_id, p.nodes[1].node.sequence_id, ahead(p, 2));
    EXPECT_TRUE(tracker.on_state(s).release_more);
}

TEST(TrackerCharging, SucceedsWhenCharged) {
    auto task = execute_into_room(5);
    task.kind = agent::TaskKind::kCharging;
    task.charge_to_pct = 90;
    task.goals = {{7, {25.0, 10.0}, std::nullopt, 0}};
    task.path = {};
    OrderTracker tracker(plan_order(task, start(), options()));
    auto s = state_of(tracker.plan().order_id, tracker.plan().last_sequence_id(), {});
    s.action_states = actions_of(tracker.plan(), ActionStatus::kFinished);
    s.battery_charge_pct = 50;
    s.charging = true;
    EXPECT_FALSE(tracker.on_state(s).outcome);
    s.battery_charge_pct = 90;
    const auto step = tracker.on_state(s);
    ASSERT_TRUE(step.outcome);
    EXPECT_TRUE(step.outcome->succeeded);
}

}  // namespace
}  // namespace roomwise::vda5050
