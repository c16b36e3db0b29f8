#include "vda5050_bridge/vehicle/simulated_vehicle.hpp"

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "vda5050_bridge/door_actions.hpp"
#include "vda5050_bridge/order_tracker.hpp"
#include "vda5050_bridge/schema_validator.hpp"

namespace roomwise::vda5050 {
namespace {

using namespace testing;

class Vehicle : public ::testing::Test {
protected:
    Vehicle() : vehicle_(config(), start(), 90.0) {}
    static SimulatedVehicleConfig config() {
        SimulatedVehicleConfig c;
        c.id = testing::vehicle();
        c.motion = {1.0, 2.0};
        return c;
    }
    void doors(bool door1_open) {
        vehicle_.set_doors({{1, {3.175, 9.2}, door1_open, t0()}, {2, {9.375, 9.2}, true, t0()}});
    }
    /// Drive for up to `s` simulated seconds, feeding each state into `tracker`; the outcome.
    std::optional<agent::TaskOutcome> run(OrderTracker& tracker, OrderOptions opts,
                                          double s = 120) {
        for (int i = 0; i < static_cast<int>(s * 10); ++i) {
            now_ = now_ + std::chrono::milliseconds(100);
            vehicle_.step(domain::Seconds(0.1), now_);
            const auto state = vehicle_.state(Header{0, now_, testing::vehicle()});
            EXPECT_TRUE(validator().validate(Topic::kState, to_json(state)).ok());
            auto step = tracker.on_state(state);
            for (const auto& o : step.observations) observations_.push_back(o);
            if (step.release_more) {
                if (auto u = release_more(tracker.plan(), opts, header()))
                    vehicle_.on_order(*u, now_);
            }
            if (step.outcome) return step.outcome;
        }
        return std::nullopt;
    }
    static const SchemaValidator& validator() {
        static const auto v = *SchemaValidator::create();
        return *v;
    }
    SimulatedVehicle vehicle_;
    domain::Timestamp now_ = t0();
    std::vector<agent::DoorObservation> observations_;
};

TEST_F(Vehicle, DrivesAnOrderToTheEnd) {
    doors(true);
    auto plan = plan_order(execute_into_room(), start(), options());
    const auto order = first_order(plan, options(), header());
    OrderTracker tracker(std::move(plan));
    vehicle_.on_order(order, now_);
    EXPECT_EQ(vehicle_.order_id(), "roomwise-42");
    const auto outcome = run(tracker, options());
    ASSERT_TRUE(outcome);
    EXPECT_TRUE(outcome->succeeded) << outcome->description;
    EXPECT_NEAR(vehicle_.pose().x_m, 3.2, 1e-6);
    EXPECT_NEAR(vehicle_.pose().y_m, 5.0, 1e-6);
    EXPECT_LT(vehicle_.battery_pct(), 90.0);
    ASSERT_FALSE(observations_.empty());
    EXPECT_TRUE(observations_.front().open);
}

TEST_F(Vehicle, StopsAtAClosedDoor) {
    doors(false);
    auto plan = plan_order(execute_into_room(), start(), options());
    const auto order = first_order(plan, options(), header());
    OrderTracker tracker(std::move(plan));
    vehicle_.on_order(order, now_);
    const auto outcome = run(tracker, options());
    ASSERT_TRUE(outcome);
    EXPECT_FALSE(outcome->succeeded);
    EXPECT_EQ(outcome->description, "door closed");
    EXPECT_NEAR(vehicle_.pose().y_m, 9.2, 1e-6);  // at the door, not in the room
    auto s = vehicle_.state(header());
    EXPECT_FALSE(s.node_states.empty());
    EXPECT_FALSE(s.driving);
    // cancelOrder clears it; a new order is then accepted.
    vehicle_.on_instant_actions(
        InstantActions{header(), {Action{"cancelOrder", "c1", BlockingType::kNone, {}, ""}}}, now_);
    s = vehicle_.state(header());
    EXPECT_TRUE(s.node_states.empty());
    EXPECT_TRUE(s.errors.empty());
}

TEST_F(Vehicle, FollowsOrderUpdatesAndWaitsAtTheEndOfTheBase) {
    doors(true);
    auto opts = options();
    opts.release_nodes = 3;
    auto plan = plan_order(execute_into_room(), start(), opts);
    const auto order = first_order(plan, opts, header());
    const auto last_base = plan.nodes[2].node.sequence_id;
    // Without updates the vehicle stops at the last released node.
    SimulatedVehicle lone(config(), start(), 90.0);
    lone.on_order(order, now_);
    for (int i = 0; i < 600; ++i) lone.step(domain::Seconds(0.1), now_);
    EXPECT_EQ(lone.state(header()).last_node_sequence_id, last_base);
    EXPECT_FALSE(lone.driving());
    // With the tracker releasing more it arrives.
    OrderTracker tracker(std::move(plan));
    vehicle_.on_order(order, now_);
    const auto outcome = run(tracker, opts);
    ASSERT_TRUE(outcome);
    EXPECT_TRUE(outcome->succeeded) << outcome->description;
    EXPECT_GE(tracker.plan().update_id, 1u);
}

TEST_F(Vehicle, RefusesAnOrderFarAwayOrWhileBusy) {
    auto far = execute_into_room(1);
    auto plan = plan_order(far, domain::Pose2{40, 10, 0}, options());
    vehicle_.on_order(first_order(plan, options(), header()), now_);
    auto s = vehicle_.state(header());
    ASSERT_EQ(s.errors.size(), 1u);
    EXPECT_EQ(s.errors[0].error_type, "noRouteError");
    OrderTracker refused(plan);
    const auto step = refused.on_state(s);
    ASSERT_TRUE(step.outcome);
    EXPECT_NE(step.outcome->description.find("noRouteError"), std::string::npos);

    auto p1 = plan_order(execute_into_room(2), start(), options());
    vehicle_.on_order(first_order(p1, options(), header()), now_);
    auto p2 = plan_order(execute_into_room(3), start(), options());
    vehicle_.on_order(first_order(p2, options(), header()), now_);
    s = vehicle_.state(header());
    EXPECT_EQ(s.order_id, "roomwise-2");
    EXPECT_EQ(s.errors.back().error_type, "orderError");
}

TEST_F(Vehicle, ChargesAtTheStationUntilChargeTo) {
    auto task = execute_into_room(11);
    task.kind = agent::TaskKind::kCharging;
    task.station_id = 1;
    task.charge_to_pct = 95;
    task.goals = {{7, {1.0, 10.0}, std::nullopt, 0}};
    task.path = {};
    auto plan = plan_order(task, start(), options());
    const auto order = first_order(plan, options(), header());
    OrderTracker tracker(std::move(plan));
    vehicle_.on_order(order, now_);
    const auto outcome = run(tracker, options(), 300);
    ASSERT_TRUE(outcome);
    EXPECT_TRUE(outcome->succeeded) << outcome->description;
    EXPECT_GE(vehicle_.battery_pct(), 94.5);
    EXPECT_TRUE(vehicle_.state(header()).charging);
    vehicle_.on_instant_actions(
        InstantActions{header(), {Action{"stopCharging", "s1", BlockingType::kNone, {}, ""}}},
        now_);
    EXPECT_FALSE(vehicle_.state(header()).charging);
}

TEST_F(Vehicle, UnknownInstantActionsFail) {
    vehicle_.on_instant_actions(
        InstantActions{header(), {Action{"liftForks", "x1", BlockingType::kHard, {}, ""}}}, now_);
    const auto s = vehicle_.state(header());
    ASSERT_EQ(s.action_states.size(), 1u);
    EXPECT_EQ(s.action_states[0].status, ActionStatus::kFailed);
}

TEST_F(Vehicle, FactsheetValidates) {
    EXPECT_TRUE(validator().validate(Topic::kFactsheet, vehicle_.factsheet(header())).ok())
        << validator().validate(Topic::kFactsheet, vehicle_.factsheet(header()));
    const auto summary = parse_factsheet(vehicle_.factsheet(header()));
    ASSERT_TRUE(summary.ok());
    EXPECT_EQ(summary->series_name, "roomwise-sim");
}

}  // namespace
}  // namespace roomwise::vda5050
