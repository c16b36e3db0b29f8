#include "allocator/allocator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "fakes.hpp"

namespace roomwise::allocator {
namespace {

using namespace testing;
using domain::StationStatus;

class AllocatorTest : public ::testing::Test {
protected:
    domain::Building building = test_building();
    FakeEstimator estimator;
    FakeLookup lookup;
    Timestamp now = monday_10am();
    domain::CostModel model;  // the defaults of domain/weights.hpp
    AllocatorConfig config;

    domain::AllocationSnapshot snapshot_with_stations_and_doors() const {
        domain::AllocationSnapshot s;
        s.stations = {station(building, 0), station(building, 1)};
        for (int i = 0; i < 3; ++i) s.doors.push_back(door_state(building, i, now - 1h));
        return s;
    }
    Decision decide(const domain::TaskRequest& r, const domain::AllocationSnapshot& s,
                    const AllocateOptions& o = {}) const {
        return Allocator(building, estimator, lookup, config).decide(now, r, s, model, o);
    }
};

TEST_F(AllocatorTest, ChargesStrictlyBelowTheThreshold) {
    model.thresholds.reserve_battery_pct = 0.0;  // else 10.1 % could not keep a 10 % reserve
    auto snap = snapshot_with_stations_and_doors();
    const auto low = decide(request_at({5, 0}, 9.9), snap);
    ASSERT_EQ(low.kind, DecisionKind::kCharging) << low.reason;
    ASSERT_TRUE(low.offer);
    EXPECT_EQ(low.offer->type, domain::TaskType::kCharging);
    EXPECT_EQ(low.offer->goals.at(0).target_id, 1);  // 5 m away vs 25 m
    EXPECT_EQ(low.offer->goals.at(0).expected_arrival, now + 5s);
    EXPECT_TRUE(low.offer->task_ids.empty());
    EXPECT_NE(low.reason.find("9.9"), std::string::npos) << low.reason;

    EXPECT_NE(decide(request_at({5, 0}, 10.1), snap).kind, DecisionKind::kCharging);
    EXPECT_NE(decide(request_at({5, 0}, 10.0), snap).kind, DecisionKind::kCharging);
}

TEST_F(AllocatorTest, StationChoiceTradesDistanceAgainstRemainingTime) {
    domain::AllocationSnapshot snap;
    const auto robot = request_at({2, 0}, 5.0);  // s1 2 m (0.2 %), s2 28 m (2.8 %)
    snap.stations = {station(building, 0, StationStatus::kCharging, 600.0), station(building, 1)};
    auto d = decide(robot, snap);
    ASSERT_EQ(d.kind, DecisionKind::kCharging);
    EXPECT_EQ(d.offer->goals[0].target_id, 2) << "free station preferred: 0.2 + 30 > 2.8";
    ASSERT_EQ(d.alternatives.size(), 1u);
    EXPECT_EQ(d.alternatives[0].goals[0].target_id, 1);
    EXPECT_NEAR(d.alternatives[0].terms.time, 0.05 * 600.0, 1e-9);

    snap.stations[0].remaining = domain::Seconds(20.0);  // 0.2 + 1.0 < 2.8
    d = decide(robot, snap);
    EXPECT_EQ(d.offer->goals[0].target_id, 1) << "busy station much cheaper wins";

    snap.stations[0] = station(building, 0, StationStatus::kReserved, 600.0);
    snap.stations[0].robot_id = robot.robot_id;  // reserved for this very robot
    d = decide(robot, snap);
    EXPECT_EQ(d.offer->goals[0].target_id, 1);
    EXPECT_DOUBLE_EQ(d.offer->inputs.remaining_s, 0.0);
}

TEST_F(AllocatorTest, UnreachableStationsAreSkipped) {
    domain::AllocationSnapshot snap;
    snap.stations = {station(building, 0), station(building, 1)};
    estimator.unreachable = {building.stations[0].position};
    auto d = decide(request_at({2, 0}, 5.0), snap);
    ASSERT_EQ(d.kind, DecisionKind::kCharging);
    EXPECT_EQ(d.offer->goals[0].target_id, 2);
    estimator.unreachable.push_back(building.stations[1].position);
    d = decide(request_at({2, 0}, 5.0), snap);
    EXPECT_EQ(d.kind, DecisionKind::kIdle);
    EXPECT_GT(d.retry_after.count(), 0);
    EXPECT_FALSE(d.offer);
}

TEST_F(AllocatorTest, ChainOfferedInOrderWithArrivalTimes) {
    auto snap = snapshot_with_stations_and_doors();
    snap.pending_execute = {execute_task(3, {22, 0}, now, 2, 2), execute_task(1, {2, 0}, now),
                            execute_task(2, {12, 0}, now, 2, 1)};
    snap.unfinished_ids = {1, 2, 3};
    const auto d = decide(request_at({0, 0}), snap);
    ASSERT_EQ(d.kind, DecisionKind::kExecute) << d.reason;
    EXPECT_EQ(d.offer->task_ids, (std::vector<domain::TaskId>{1, 2, 3}));
    ASSERT_EQ(d.offer->goals.size(), 3u);
    EXPECT_EQ(d.offer->goals[0].target_id, 101);
    EXPECT_EQ(d.offer->goals[0].task_id, 1);
    EXPECT_EQ(d.offer->goals[0].expected_arrival, now + 2s);
    EXPECT_EQ(d.offer->goals[1].expected_arrival, now + 12s);
    EXPECT_EQ(d.offer->goals[2].expected_arrival, now + 22s);
    EXPECT_EQ(d.offer->inputs.goals, 3);
    EXPECT_NEAR(d.offer->inputs.battery_pct, 2.2, 1e-9);
    EXPECT_NEAR(d.offer->terms.battery, 2.2 / 3.0, 1e-9);
    EXPECT_NEAR(d.offer->cost, d.offer->terms.sum(), 1e-12);
    EXPECT_LT(d.offer->cost, model.execute.threshold);
    EXPECT_EQ(d.candidates_considered, 1u);
}

TEST_F(AllocatorTest, PrerequisiteHeldElsewhereAndFutureStartAreNotOffered) {
    auto snap = snapshot_with_stations_and_doors();
    auto later = execute_task(2, {4, 0}, now);
    later.earliest_start = now + 5min;
    snap.pending_execute = {execute_task(1, {2, 0}, now, 4, 9), later};
    snap.unfinished_ids = {1, 2, 9};  // 9 is Running on another robot
    auto d = decide(request_at({0, 0}), snap);
    EXPECT_EQ(d.kind, DecisionKind::kGather) << d.reason;
    EXPECT_EQ(d.stats.ineligible_tasks, 2u);

    now += 5min;  // task 2 is startable now
    d = decide(request_at({0, 0}), snap);
    ASSERT_EQ(d.kind, DecisionKind::kExecute) << d.reason;
    EXPECT_EQ(d.offer->task_ids, (std::vector<domain::TaskId>{2}));
}

TEST_F(AllocatorTest, NothingBelowThresholdGathers) {
    auto snap = snapshot_with_stations_and_doors();
    snap.pending_execute = {execute_task(1, {2, 0}, now)};
    snap.unfinished_ids = {1};
    model.execute.threshold = 5.0;  // the fresh priority-2 task costs about 10.2
    const auto d = decide(request_at({0, 0}), snap);
    ASSERT_EQ(d.kind, DecisionKind::kGather) << d.reason;
    EXPECT_EQ(d.offer->type, domain::TaskType::kGatherEnvironmentInfo);
    EXPECT_EQ(d.stats.above_threshold, 1u);
    EXPECT_NE(d.reason.find("threshold"), std::string::npos);
}

TEST_F(AllocatorTest, GatherPrefersStaleAndNeverMeasuredDoors) {
    model = zero_model();
    config.min_door_staleness_s = 0.0;  // this test compares doors measured seconds ago
    model.door.time = 0.001;
    domain::AllocationSnapshot snap;
    snap.stations = {station(building, 0)};
    snap.doors = {door_state(building, 0, now - 1h), door_state(building, 1, now - 10s),
                  door_state(building, 2, std::nullopt)};
    auto d = decide(request_at({12, 0}), snap);
    ASSERT_EQ(d.kind, DecisionKind::kGather);
    EXPECT_EQ(d.offer->goals[0].target_id, 3) << "never measured counts as very stale";
    EXPECT_DOUBLE_EQ(d.offer->inputs.staleness_s, config.door_staleness_cap_s);
    snap.doors[2].last_update = now - 1s;
    d = decide(request_at({12, 0}), snap);
    EXPECT_EQ(d.offer->goals[0].target_id, 1);
    ASSERT_EQ(d.alternatives.size(), 2u);
    EXPECT_EQ(d.alternatives[0].goals[0].target_id, 2);
    EXPECT_EQ(d.alternatives[1].goals[0].target_id, 3);
}

TEST_F(AllocatorTest, FreshlyMeasuredDoorsAreNotGathered) {
    model = zero_model();
    config.min_door_staleness_s = 600.0;
    domain::AllocationSnapshot snap;
    snap.stations = {station(building, 0)};
    // The robot stands at door 1, measured 30 s ago; door 2 was measured 20 min ago.
    snap.doors = {door_state(building, 0, now - 30s), door_state(building, 1, now - 20min)};
    auto d = decide(request_at(building.doors[0].position), snap);
    ASSERT_EQ(d.kind, DecisionKind::kGather);
    EXPECT_EQ(d.offer->goals[0].target_id, 2);
    EXPECT_TRUE(d.alternatives.empty()) << "door 1 must not be offered at all";
    snap.doors[1].last_update = now - 5min;
    d = decide(request_at(building.doors[0].position), snap);
    EXPECT_EQ(d.kind, DecisionKind::kIdle) << "every door is fresh: nothing worth gathering";
}

TEST_F(AllocatorTest, GatherPrefersUncertainDoors) {
    model = zero_model();
    model.door.possibility = 1.0;
    lookup.fn = [](domain::DoorId id, Timestamp) { return id == 1 ? 0.95 : id == 2 ? 0.05 : 0.45; };
    auto snap = snapshot_with_stations_and_doors();
    const auto d = decide(request_at({12, 0}), snap);
    ASSERT_EQ(d.kind, DecisionKind::kGather);
    EXPECT_EQ(d.offer->goals[0].target_id, 3);
}

TEST_F(AllocatorTest, UsedDoorsAreSkippedOrPenalised) {
    model = zero_model();
    config.min_door_staleness_s = 0.0;  // doors 2 and 3 were measured just now
    model.door.time = 0.001;
    model.door.is_used = 1000.0;
    domain::AllocationSnapshot snap;
    snap.doors = {door_state(building, 0, std::nullopt, true), door_state(building, 1, now),
                  door_state(building, 2, now)};
    auto d = decide(request_at({12, 0}), snap);
    EXPECT_NE(d.offer->goals[0].target_id, 1) << "used door skipped";

    config.skip_used_doors = false;
    d = decide(request_at({12, 0}), snap);
    EXPECT_NE(d.offer->goals[0].target_id, 1) << "used door penalised";
    model.door.is_used = 0.0;
    d = decide(request_at({12, 0}), snap);
    EXPECT_EQ(d.offer->goals[0].target_id, 1) << "without the penalty the stalest door wins";

    config.skip_used_doors = true;
    for (auto& door : snap.doors) door.is_used = true;
    d = decide(request_at({12, 0}), snap);
    EXPECT_EQ(d.kind, DecisionKind::kIdle) << d.reason;
    EXPECT_EQ(d.retry_after, config.idle_retry_after);
}

TEST_F(AllocatorTest, IdleWhenGatherDisabledWithRetryHint) {
    auto snap = snapshot_with_stations_and_doors();
    model.thresholds.gather_enabled = false;
    auto d = decide(request_at({0, 0}), snap);
    EXPECT_EQ(d.kind, DecisionKind::kIdle);
    EXPECT_NE(d.reason.find("gathering disabled"), std::string::npos) << d.reason;
    EXPECT_EQ(d.retry_after, 30s);

    auto soon = execute_task(1, {2, 0}, now);
    soon.earliest_start = now + 10s;
    snap.pending_execute = {soon};
    snap.unfinished_ids = {1};
    d = decide(request_at({0, 0}), snap);
    EXPECT_EQ(d.kind, DecisionKind::kIdle);
    EXPECT_EQ(d.retry_after, 10s);
}

TEST_F(AllocatorTest, PossibilityIsLookedUpAtArrivalTime) {
    model = zero_model();
    model.execute.possibility = 10.0;
    auto snap = snapshot_with_stations_and_doors();
    // A: in room 1, about 38 m away, door 1 reached after about 36 s.
    // B: in room 3, about 18 m away, door 3 always 0.5.
    snap.pending_execute = {execute_task(1, {2, 4}, now), execute_task(2, {22, 4}, now)};
    snap.unfinished_ids = {1, 2};
    Timestamp opens_at = now + 30s;
    lookup.fn = [&](domain::DoorId id, Timestamp at) {
        if (id == 1) return at < opens_at ? 0.05 : 0.95;
        return 0.5;
    };
    auto d = decide(request_at({40, 0}), snap);
    ASSERT_EQ(d.kind, DecisionKind::kExecute);
    EXPECT_EQ(d.offer->task_ids, (std::vector<domain::TaskId>{1}))
        << "door 1 is closed now but open when the robot gets there";
    EXPECT_NEAR(d.offer->inputs.possibility, 0.95, 1e-12);
    bool asked_door1_later = false;
    for (const auto& [id, at] : lookup.asked) {
        if (id == 1 && at > now + 30s && at < now + 39s) asked_door1_later = true;
    }
    EXPECT_TRUE(asked_door1_later);

    opens_at = now + 60s;  // still closed on arrival
    d = decide(request_at({40, 0}), snap);
    EXPECT_EQ(d.offer->task_ids, (std::vector<domain::TaskId>{2}));
}

TEST_F(AllocatorTest, RoomToRoomLegCountsBothDoors) {
    model = zero_model();
    model.execute.possibility = 10.0;
    auto snap = snapshot_with_stations_and_doors();
    snap.pending_execute = {execute_task(1, {12, 4}, now)};  // room 2
    snap.unfinished_ids = {1};
    lookup.fn = [](domain::DoorId id, Timestamp) { return id == 1 ? 0.5 : id == 2 ? 0.8 : 0.1; };
    const auto d = decide(request_at({2, 4}), snap);  // from inside room 1
    ASSERT_EQ(d.kind, DecisionKind::kExecute);
    EXPECT_NEAR(d.offer->inputs.possibility, 0.5 * 0.8, 1e-12);
}

TEST_F(AllocatorTest, ReserveBatteryExcludesAFarTask) {
    model.thresholds.reserve_battery_pct = 10.0;
    model.execute.threshold = 1e9;
    auto snap = snapshot_with_stations_and_doors();
    // 9.5 % to the task, then 6.5 % to the nearest station (s2, 65 m away).
    snap.pending_execute = {execute_task(1, {95, 0}, now)};
    snap.unfinished_ids = {1};
    auto d = decide(request_at({0, 0}, 20.0), snap);
    EXPECT_EQ(d.kind, DecisionKind::kGather) << d.reason;
    EXPECT_EQ(d.stats.reserve_rejected, 1u);

    d = decide(request_at({0, 0}, 26.1), snap);  // 26.1 - 9.5 - 6.5 = 10.1 >= 10
    ASSERT_EQ(d.kind, DecisionKind::kExecute) << d.reason;
    EXPECT_NEAR(d.offer->inputs.reserve_after_pct, 10.1, 1e-9);

    // Nothing else to do: rather charge than idle above the charging threshold forever.
    model.thresholds.gather_enabled = false;
    d = decide(request_at({0, 0}, 20.0), snap);
    EXPECT_EQ(d.kind, DecisionKind::kCharging) << d.reason;
    config.charge_when_reserve_blocks = false;
    d = decide(request_at({0, 0}, 20.0), snap);
    EXPECT_EQ(d.kind, DecisionKind::kIdle) << d.reason;
}

TEST_F(AllocatorTest, UnreachableTasksAreSkipped) {
    auto snap = snapshot_with_stations_and_doors();
    snap.pending_execute = {execute_task(1, {2, 0}, now), execute_task(2, {4, 0}, now, 2, 1),
                            execute_task(3, {6, 0}, now)};
    snap.unfinished_ids = {1, 2, 3};
    estimator.unreachable = {Point2{4, 0}};  // second leg of chain 1-2 is unreachable
    const auto d = decide(request_at({0, 0}), snap);
    ASSERT_EQ(d.kind, DecisionKind::kExecute);
    EXPECT_EQ(d.offer->task_ids, (std::vector<domain::TaskId>{3}));
    EXPECT_EQ(d.stats.unreachable, 1u);
}

TEST_F(AllocatorTest, AlternativesAreRankedAndExclusionsRespected) {
    model = zero_model();
    model.execute.battery = 1.0;
    auto snap = snapshot_with_stations_and_doors();
    snap.pending_execute = {execute_task(1, {9, 0}, now), execute_task(2, {3, 0}, now),
                            execute_task(3, {6, 0}, now), execute_task(4, {12, 0}, now),
                            execute_task(5, {15, 0}, now)};
    snap.unfinished_ids = {1, 2, 3, 4, 5};
    AllocateOptions opts;
    opts.max_alternatives = 2;
    auto d = decide(request_at({0, 0}), snap, opts);
    ASSERT_EQ(d.kind, DecisionKind::kExecute);
    EXPECT_EQ(d.offer->task_ids, (std::vector<domain::TaskId>{2}));
    ASSERT_EQ(d.alternatives.size(), 2u);
    EXPECT_EQ(d.alternatives[0].task_ids, (std::vector<domain::TaskId>{3}));
    EXPECT_EQ(d.alternatives[1].task_ids, (std::vector<domain::TaskId>{1}));
    EXPECT_EQ(d.candidates_considered, 5u);

    opts.excluded_tasks = {2};
    d = decide(request_at({0, 0}), snap, opts);
    EXPECT_EQ(d.offer->task_ids, (std::vector<domain::TaskId>{3}));
}

TEST_F(AllocatorTest, OneBatchQueryFromTheRobot) {
    auto snap = snapshot_with_stations_and_doors();
    for (int i = 1; i <= 50; ++i) {
        snap.pending_execute.push_back(execute_task(i, {0.5 * i, 0}, now));
        snap.unfinished_ids.push_back(i);
    }
    const auto d = decide(request_at({0, 0}), snap);
    ASSERT_EQ(d.kind, DecisionKind::kExecute);
    // One coarse batch from the robot, one exact batch for the best 16; the reserve of each
    // offer checked (winner + 3) asks single trips to the 2 stations, which the real planner
    // caches per pair.
    EXPECT_EQ(estimator.coarse_calls, 1);
    EXPECT_EQ(estimator.batch_calls, 1);
    EXPECT_EQ(estimator.single_calls, 4 * 2);
}

TEST_F(AllocatorTest, BestCoarseCandidatesAreReRankedWithExactCosts) {
    model = zero_model();
    model.execute.battery = 1.0;
    auto snap = snapshot_with_stations_and_doors();
    // Task 1 is nearer, but its coarse route looks 5 m longer than task 2's whole trip.
    snap.pending_execute = {execute_task(1, {3, 0}, now), execute_task(2, {5, 0}, now),
                            execute_task(3, {9, 0}, now)};
    snap.unfinished_ids = {1, 2, 3};
    estimator.coarse_extra_m = {{Point2{3, 0}, 5.0}};
    auto d = decide(request_at({0, 0}), snap);
    ASSERT_EQ(d.kind, DecisionKind::kExecute);
    EXPECT_EQ(d.offer->task_ids, (std::vector<domain::TaskId>{1}));
    // The offer carries the exact cost: 3 m at 0.1 %/m, one goal.
    EXPECT_NEAR(d.offer->inputs.battery_pct, 0.3, 1e-9);
    ASSERT_FALSE(d.alternatives.empty());
    EXPECT_EQ(d.alternatives[0].task_ids, (std::vector<domain::TaskId>{2}));

    // Refining only the single best coarse candidate cannot see task 1's exact cost.
    AllocatorConfig narrow;
    narrow.refine_best = 1;
    const Allocator one(building, estimator, lookup, narrow);
    d = one.decide(now, request_at({0, 0}), snap, model);
    ASSERT_EQ(d.kind, DecisionKind::kExecute);
    EXPECT_EQ(d.offer->task_ids, (std::vector<domain::TaskId>{2}));
}

TEST(AllocatorConfigTest, RefineBestMustBePositive) {
    AllocatorConfig c;
    c.refine_best = 0;
    EXPECT_FALSE(validate(c).ok());
}

TEST_F(AllocatorTest, ThousandTasksDecideQuickly) {
    auto snap = snapshot_with_stations_and_doors();
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> x(0.0, 30.0), y(-1.0, 6.0);
    std::uniform_int_distribution<int> prio(2, 4);
    for (int i = 1; i <= 1000; ++i) {
        // Every fifth task depends on the one before: chains of length 2.
        auto t = execute_task(i, {x(rng), y(rng)}, now - std::chrono::seconds(i), prio(rng),
                              i % 5 == 0 ? std::optional<domain::TaskId>(i - 1) : std::nullopt);
        snap.pending_execute.push_back(t);
        snap.unfinished_ids.push_back(i);
    }
    const Allocator alloc(building, estimator, lookup, config);
    std::vector<double> ms;
    for (int rep = 0; rep < 50; ++rep) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto d = alloc.decide(now, request_at({15, 0}), snap, model);
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        ASSERT_EQ(d.kind, DecisionKind::kExecute);
        ASSERT_EQ(d.stats.chains, 800u);
    }
    std::sort(ms.begin(), ms.end());
    RecordProperty("p99_ms", std::to_string(ms[ms.size() * 99 / 100]));
    std::printf("1000 tasks: median %.3f ms, max %.3f ms\n", ms[ms.size() / 2], ms.back());
    EXPECT_LT(ms[ms.size() / 2], 50.0);  // loose: unit tests run on shared machines
}

}  // namespace
}  // namespace roomwise::allocator
