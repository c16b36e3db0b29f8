// Each weight moves the choice the way docs/cost-model.md says.
#include <gtest/gtest.h>

#include "allocator/allocator.hpp"
#include "fakes.hpp"

namespace roomwise::allocator {
namespace {

using namespace testing;

class WeightDirection : public ::testing::Test {
protected:
    domain::Building building = test_building();
    FakeEstimator estimator;
    FakeLookup lookup;
    Timestamp now = monday_10am();
    domain::CostModel model = zero_model();
    domain::AllocationSnapshot snap;

    void SetUp() override { snap.stations = {station(building, 0), station(building, 1)}; }
    void add(const domain::Task& t) {
        snap.pending_execute.push_back(t);
        snap.unfinished_ids.push_back(t.id);
    }
    Decision decide(domain::Point2 at, double battery = 80.0) const {
        return allocate(now, request_at(at, battery), snap, model, building, estimator, lookup);
    }
    domain::TaskId chosen_task(domain::Point2 at) const {
        const auto d = decide(at);
        EXPECT_EQ(d.kind, DecisionKind::kExecute) << d.reason;
        return d.offer ? d.offer->task_ids.at(0) : -1;
    }
    domain::TargetId chosen_target(domain::Point2 at, double battery = 80.0) const {
        const auto d = decide(at, battery);
        EXPECT_TRUE(d.offer) << d.reason;
        return d.offer ? d.offer->goals.at(0).target_id : -1;
    }
};

TEST_F(WeightDirection, RaisingPriorityWeightMakesTheHighPriorityTaskWin) {
    add(execute_task(1, {3, 0}, now, 2));   // near, low priority
    add(execute_task(2, {25, 0}, now, 4));  // far, high priority
    model.execute.battery = 1.0;
    EXPECT_EQ(chosen_task({0, 0}), 1);
    model.execute.priority = 2.0;
    EXPECT_EQ(chosen_task({0, 0}), 2);
}

TEST_F(WeightDirection, RaisingBatteryWeightMakesTheNearTaskWin) {
    add(execute_task(1, {3, 0}, now, 2));
    add(execute_task(2, {25, 0}, now, 4));
    model.execute.priority = 1.0;
    model.execute.battery = 0.1;
    EXPECT_EQ(chosen_task({0, 0}), 2);
    model.execute.battery = 1.0;
    EXPECT_EQ(chosen_task({0, 0}), 1);
}

TEST_F(WeightDirection, BatteryIsPerGoal) {
    // Two goals 20 m in total vs one goal 12 m: B/n favours the chain (10 < 12).
    add(execute_task(1, {10, 0}, now));
    add(execute_task(2, {20, 0}, now, 2, 1));
    add(execute_task(3, {-12, 0}, now));
    model.execute.battery = 1.0;
    const auto d = decide({0, 0});
    EXPECT_EQ(d.offer->task_ids, (std::vector<domain::TaskId>{1, 2}));
}

TEST_F(WeightDirection, RaisingWaitingWeightMakesTheOldTaskWin) {
    add(execute_task(1, {3, 0}, now));          // near, just created
    add(execute_task(2, {25, 0}, now - 500s));  // far, waited 500 s
    model.execute.battery = 1.0;
    EXPECT_EQ(chosen_task({0, 0}), 1);
    model.execute.waiting = 0.01;
    EXPECT_EQ(chosen_task({0, 0}), 2);
}

TEST_F(WeightDirection, RaisingPossibilityWeightAvoidsClosedDoors) {
    lookup.fn = [](domain::DoorId, Timestamp) { return 0.1; };
    add(execute_task(1, {2, 4}, now));   // near, behind door 1 (p = 0.1)
    add(execute_task(2, {25, 0}, now));  // far, in the corridor: no door
    model.execute.battery = 1.0;
    EXPECT_EQ(chosen_task({2, 0}), 1);
    model.execute.possibility = 10.0;
    EXPECT_EQ(chosen_task({2, 0}), 2);
}

TEST_F(WeightDirection, RaisingThresholdAdmitsCostlierTasks) {
    for (int i = 0; i < 3; ++i) snap.doors.push_back(door_state(building, i));
    add(execute_task(1, {25, 0}, now));
    model.execute.battery = 1.0;  // cost 2.5
    model.execute.threshold = 2.0;
    EXPECT_EQ(decide({0, 0}).kind, DecisionKind::kGather);
    model.execute.threshold = 3.0;
    EXPECT_EQ(decide({0, 0}).kind, DecisionKind::kExecute);
}

TEST_F(WeightDirection, DoorBatteryAgainstStaleness) {
    // Door 1 is older than the allocator's minimum staleness, so both can be gathered.
    snap.doors = {door_state(building, 0, now - 15min), door_state(building, 2, now - 2h)};
    model.door.battery = 1.0;  // door 1: 0.25 %, door 3: 2.2 % from (0, 0)
    EXPECT_EQ(chosen_target({0, 0}), 1);
    model.door.time = 0.01;  // door 3 is 6300 s staler: 63 lower
    EXPECT_EQ(chosen_target({0, 0}), 3);
    model.door.battery = 100.0;
    EXPECT_EQ(chosen_target({0, 0}), 1);
}

TEST_F(WeightDirection, RaisingDoorPossibilityWeightFavoursUncertainDoors) {
    lookup.fn = [](domain::DoorId id, Timestamp) { return id == 1 ? 1.0 : 0.5; };
    snap.doors = {door_state(building, 0, now - 1h), door_state(building, 2, now - 1h)};
    model.door.battery = 1.0;
    EXPECT_EQ(chosen_target({0, 0}), 1);
    model.door.possibility = 10.0;
    EXPECT_EQ(chosen_target({0, 0}), 3);
}

TEST_F(WeightDirection, StationTimeWeightAgainstDistance) {
    snap.stations = {station(building, 0, domain::StationStatus::kCharging, 300.0),
                     station(building, 1)};
    model.station.battery = 1.0;  // s1 0.2 %, s2 2.8 % from (2, 0)
    EXPECT_EQ(chosen_target({2, 0}, 5.0), 1);
    model.station.time = 0.05;
    EXPECT_EQ(chosen_target({2, 0}, 5.0), 2);
}

TEST_F(WeightDirection, ChargingAndReserveThresholds) {
    add(execute_task(1, {25, 0}, now));
    model.execute.battery = 1.0;
    EXPECT_EQ(decide({0, 0}, 25.0).kind, DecisionKind::kExecute);
    model.thresholds.charging_battery_pct = 30.0;
    EXPECT_EQ(decide({0, 0}, 25.0).kind, DecisionKind::kCharging);
    model.thresholds.charging_battery_pct = 10.0;
    model.thresholds.reserve_battery_pct = 22.5;  // 25 - 2.5 - 0.5 = 22 < 22.5
    EXPECT_NE(decide({0, 0}, 25.0).kind, DecisionKind::kExecute);
}

}  // namespace
}  // namespace roomwise::allocator
