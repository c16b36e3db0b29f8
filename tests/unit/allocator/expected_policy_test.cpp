// The expected-cost policy (docs/cost-model.md, "The expected policy"): open windows, deferral,
// retries at the predicted reopening, deadlines. A fake lookup and explicit times throughout.
#include <gtest/gtest.h>

#include <chrono>

#include "allocator/allocator.hpp"
#include "allocator/door_outlook.hpp"
#include "allocator/expected_cost.hpp"
#include "fakes.hpp"

namespace roomwise::allocator {
namespace {

using namespace testing;

constexpr domain::DoorId kDoor = 2;  // the door of room 2, at (12, 1.5)

class ExpectedPolicyTest : public ::testing::Test {
protected:
    domain::Building building = test_building();
    FakeEstimator estimator;
    FakeLookup lookup;
    domain::CostModel model;
    AllocatorConfig config;
    // 60 m south of the goal (12, 4) in room 2: 60 s of travel, its door reached after 57.5 s.
    domain::TaskRequest robot = request_at({12.0, -56.0});
    static constexpr double kDoorEtaS = 57.5;

    ExpectedPolicyTest() {
        config.policy = DispatchPolicy::kExpected;
        config.expected.outlook.observation_hold_s = 600.0;  // the tests' times assume 10 minutes
        model.thresholds.gather_enabled = false;
    }

    domain::Task task_in_room_2(domain::TaskId id, Timestamp created, int priority = 2) const {
        auto t = execute_task(id, {12.0, 4.0}, created, priority);
        t.target_room = 2;
        return t;
    }
    domain::AllocationSnapshot snapshot(Timestamp now, std::vector<domain::Task> tasks) const {
        domain::AllocationSnapshot s;
        s.stations = {station(building, 0), station(building, 1)};
        for (int i = 0; i < 3; ++i) s.doors.push_back(door_state(building, i, now - 2h));
        for (auto& t : tasks) s.unfinished_ids.push_back(t.id);
        s.pending_execute = std::move(tasks);
        return s;
    }
    Decision decide(Timestamp now, const domain::AllocationSnapshot& s,
                    const AllocatorConfig& c) const {
        return decide(now, s, c, model);
    }
    Decision decide(Timestamp now, const domain::AllocationSnapshot& s, const AllocatorConfig& c,
                    const domain::CostModel& m) const {
        return Allocator(building, estimator, lookup, c).decide(now, robot, s, m);
    }
    Decision decide(Timestamp now, const domain::AllocationSnapshot& s) const {
        return decide(now, s, config);
    }
    /// Task 1 (room 2) after its fifth failure at `failed`: the store's back-off is 30 s x 2^5.
    domain::Task fifth_failure(Timestamp failed) const {
        auto task = task_in_room_2(1, failed - 1h, 4);
        task.attempts = 5;
        task.earliest_start = failed + 16min;
        return task;
    }
    /// The snapshot after `task`'s robot found its door closed at `failed`.
    domain::AllocationSnapshot found_closed(Timestamp failed, const domain::Task& task) const {
        auto snap = snapshot(failed, {task});
        snap.doors[1].open = false;
        snap.doors[1].last_update = failed;
        return snap;
    }
    static const TaskPlan* plan_of(const Decision& d, domain::TaskId id) {
        for (const auto& p : d.plans) {
            if (p.task_id == id) return &p;
        }
        return nullptr;
    }
    static Timestamp door_arrival(Timestamp start) {
        return start + std::chrono::duration_cast<domain::Duration>(domain::Seconds(kDoorEtaS));
    }
};

TEST_F(ExpectedPolicyTest, ATaskWhoseDoorOpensAtTenIsHandedOutToArriveAfterTen) {
    const Timestamp ten = monday_10am();
    const Timestamp nine_fifty = ten - 10min;
    lookup.fn = [ten](domain::DoorId door, Timestamp at) {
        if (door != kDoor) return 0.5;
        return at >= ten ? 0.9 : 0.0;
    };
    const auto snap = snapshot(nine_fifty, {task_in_room_2(1, nine_fifty - 10min, 4)});

    // The thesis policy sends the robot now: it would reach the closed door at 09:50:57.
    AllocatorConfig thesis = config;
    thesis.policy = DispatchPolicy::kThesis;
    const auto now_thesis = decide(nine_fifty, snap, thesis);
    ASSERT_EQ(now_thesis.kind, DecisionKind::kExecute) << now_thesis.reason;
    EXPECT_LT(door_arrival(nine_fifty), ten);

    // The expected policy defers it to the window and tells the robot when to ask again.
    const auto at_950 = decide(nine_fifty, snap);
    EXPECT_EQ(at_950.kind, DecisionKind::kIdle) << at_950.reason;
    EXPECT_EQ(at_950.stats.deferred, 1u);
    const TaskPlan* plan = plan_of(at_950, 1);
    ASSERT_NE(plan, nullptr);
    EXPECT_TRUE(plan->deferred);
    EXPECT_NEAR(plan->p_success, 0.9, 1e-9);
    EXPECT_GE(door_arrival(plan->planned_start), ten);
    EXPECT_LT(door_arrival(plan->planned_start), ten + 2min);
    EXPECT_LE(at_950.retry_after, std::chrono::ceil<std::chrono::seconds>(plan->planned_start -
                                                                          nine_fifty));

    // At the planned start it is handed out, and the robot reaches the door after 10:00.
    const auto at_start = decide(plan->planned_start, snap);
    ASSERT_EQ(at_start.kind, DecisionKind::kExecute) << at_start.reason;
    ASSERT_EQ(at_start.offer->task_ids, (std::vector<domain::TaskId>{1}));
    EXPECT_GE(door_arrival(plan->planned_start), ten);
    EXPECT_GE(at_start.offer->goals.front().expected_arrival, ten);
    ASSERT_NE(plan_of(at_start, 1), nullptr);
    EXPECT_FALSE(plan_of(at_start, 1)->deferred);
    EXPECT_EQ(plan_of(at_start, 1)->eta, at_start.offer->goals.front().expected_arrival);
}

TEST_F(ExpectedPolicyTest, AFailedAttemptIsRetriedAtThePredictedReopening) {
    const Timestamp failed = monday_10am();
    const Timestamp reopens = failed + 40min;
    lookup.fn = [reopens](domain::DoorId door, Timestamp at) {
        if (door != kDoor) return 0.5;
        return at >= reopens ? 0.9 : 0.05;
    };
    auto task = task_in_room_2(1, failed - 1h, 4);
    task.attempts = 1;
    task.earliest_start = failed + 30s;  // the store's back-off, 30 s x 2^0
    auto snap = snapshot(failed, {task});
    snap.doors[1].open = false;  // the robot found it closed
    snap.doors[1].last_update = failed;
    const Timestamp now = failed + 1min;

    // The thesis policy sends a robot back once the back-off has passed, into a door that is
    // predicted closed for another half hour.
    AllocatorConfig thesis = config;
    thesis.policy = DispatchPolicy::kThesis;
    EXPECT_EQ(decide(failed + 11min, snap, thesis).kind, DecisionKind::kExecute);

    const auto d = decide(now, snap);
    EXPECT_EQ(d.kind, DecisionKind::kIdle) << d.reason;
    const TaskPlan* plan = plan_of(d, 1);
    ASSERT_NE(plan, nullptr);
    ASSERT_TRUE(plan->deferred);
    EXPECT_GE(door_arrival(plan->planned_start), reopens);
    EXPECT_LT(door_arrival(plan->planned_start), reopens + 2min);
}

TEST_F(ExpectedPolicyTest, ARetryComesAtTheReopeningEvenBeforeALongBackOff) {
    const Timestamp failed = monday_10am();
    lookup.fn = [](domain::DoorId, Timestamp) { return 0.9; };
    const auto task = fifth_failure(failed);
    const auto snap = found_closed(failed, task);
    // Seen closed at 10:00, the door is taken as closed for observation_hold_s (10 min), then
    // its prediction (0.9) applies: likely open from 10:10 on, before the back-off ends.
    const Timestamp now = failed + 1min;
    const auto d = decide(now, snap);
    const TaskPlan* plan = plan_of(d, 1);
    ASSERT_NE(plan, nullptr);
    ASSERT_TRUE(plan->deferred);
    EXPECT_GE(door_arrival(plan->planned_start), failed + 10min);
    EXPECT_LT(plan->planned_start, *task.earliest_start);

    const auto later = decide(plan->planned_start, snap);
    ASSERT_EQ(later.kind, DecisionKind::kExecute) << later.reason;
    EXPECT_EQ(later.offer->task_ids, (std::vector<domain::TaskId>{1}));

    // The thesis policy keeps the back-off.
    AllocatorConfig thesis = config;
    thesis.policy = DispatchPolicy::kThesis;
    EXPECT_EQ(decide(plan->planned_start, snap, thesis).kind, DecisionKind::kIdle);
}

// The retry storm the fast engine found (docs/evaluation.md): with the back-off waived for any
// door seen closed, a door the predictor knows nothing about (p = 0.5 after the observation
// hold) was retried every observation_hold_s. Only a confident prediction skips the back-off;
// the occupancy-blind view never does.
TEST_F(ExpectedPolicyTest, AnUncertainOrBlindPredictionKeepsTheBackOff) {
    const Timestamp failed = monday_10am();
    lookup.fn = [](domain::DoorId, Timestamp) { return 0.5; };
    const auto snap = found_closed(failed, fifth_failure(failed));
    for (const Timestamp at : {failed + 11min, failed + 15min}) {
        const auto d = decide(at, snap);
        EXPECT_EQ(d.kind, DecisionKind::kIdle) << d.reason;
        EXPECT_EQ(d.stats.chains, 0u) << "held back by the store's back-off";
    }
    EXPECT_EQ(decide(failed + 17min, snap).kind, DecisionKind::kExecute);

    // Confident (0.9), the same failure is retried at the reopening (the test above); blind,
    // with the same confident lookup, it is not.
    lookup.fn = [](domain::DoorId, Timestamp) { return 0.9; };
    domain::CostModel blind = model;
    blind.execute.possibility = 0.0;
    EXPECT_EQ(decide(failed + 11min, snap, config, blind).stats.chains, 0u);
}

TEST_F(ExpectedPolicyTest, AFailureNotCausedByTheDoorKeepsTheBackOff) {
    const Timestamp failed = monday_10am();
    lookup.fn = [](domain::DoorId, Timestamp) { return 0.9; };
    auto snap = snapshot(failed, {fifth_failure(failed)});  // its door was last seen open
    const auto d = decide(failed + 1min, snap);
    EXPECT_EQ(d.kind, DecisionKind::kIdle) << d.reason;
    EXPECT_EQ(d.stats.chains, 0u);
    EXPECT_EQ(d.stats.ineligible_tasks, 1u);
}

TEST_F(ExpectedPolicyTest, ATaskNearItsDeadlineIsTriedDespiteALowProbability) {
    const Timestamp now = monday_10am();
    lookup.fn = [now](domain::DoorId door, Timestamp at) {
        if (door != kDoor) return 0.5;
        return at >= now + 10min ? 0.9 : 0.05;
    };
    // A competitor in the corridor (no door): as far away, certain to succeed.
    auto sure = execute_task(2, {72.0, -56.0}, now);
    auto risky = task_in_room_2(1, now);

    const auto without = decide(now, snapshot(now, {risky, sure}));
    ASSERT_EQ(without.kind, DecisionKind::kExecute) << without.reason;
    EXPECT_EQ(without.offer->task_ids, (std::vector<domain::TaskId>{2}));
    ASSERT_NE(plan_of(without, 1), nullptr);
    EXPECT_TRUE(plan_of(without, 1)->deferred);

    risky.deadline = now + 5min;
    const auto with = decide(now, snapshot(now, {risky, sure}));
    ASSERT_EQ(with.kind, DecisionKind::kExecute) << with.reason;
    EXPECT_EQ(with.offer->task_ids, (std::vector<domain::TaskId>{1}));
    EXPECT_NEAR(with.offer->inputs.possibility, 0.05, 1e-9);
    ASSERT_NE(plan_of(with, 1), nullptr);
    EXPECT_FALSE(plan_of(with, 1)->deferred);
}

// The waste the fast engine's attempt trace found (docs/evaluation.md, "Where trips fail"):
// after one robot found a door closed, the next robot was sent to the same door seconds later,
// for another task behind it, because a door with no good window ahead (a storage room at 0.3)
// was never deferred. A trip whose chance is below min_attempt_p waits, whatever its priority.
TEST_F(ExpectedPolicyTest, NoRobotIsSentToADoorJustSeenClosed) {
    const Timestamp failed = monday_10am();
    lookup.fn = [](domain::DoorId, Timestamp) { return 0.3; };  // never a good window (0.5)
    const auto fresh = task_in_room_2(7, failed - 5min, 4);     // another task behind the door
    const auto snap = found_closed(failed, fresh);

    const auto d = decide(failed + 10s, snap);
    EXPECT_EQ(d.kind, DecisionKind::kIdle) << d.reason;
    EXPECT_EQ(d.stats.deferred, 1u);
    const TaskPlan* plan = plan_of(d, 7);
    ASSERT_NE(plan, nullptr);
    ASSERT_TRUE(plan->deferred);
    // Held closed for observation_hold_s (10 min), then the prediction (0.3) applies.
    EXPECT_GE(door_arrival(plan->planned_start), failed + 10min);
    EXPECT_LT(door_arrival(plan->planned_start), failed + 12min);
    EXPECT_NEAR(plan->p_success, 0.3, 1e-9);

    const auto later = decide(plan->planned_start, snap);
    ASSERT_EQ(later.kind, DecisionKind::kExecute) << later.reason;
    EXPECT_EQ(later.offer->task_ids, (std::vector<domain::TaskId>{7}));

    // Blind uses no measurement and sends it at once; so does the thesis policy.
    domain::CostModel blind = model;
    blind.execute.possibility = 0.0;
    EXPECT_EQ(decide(failed + 10s, snap, config, blind).kind, DecisionKind::kExecute);
    AllocatorConfig thesis = config;
    thesis.policy = DispatchPolicy::kThesis;
    EXPECT_EQ(decide(failed + 10s, snap, thesis).kind, DecisionKind::kExecute);
}

// The floor is per door: a chain through three rooms whose doors are each 0.4 likely open has
// a product far below 0.1 (every door is passed, some twice), and is still worth a try (the
// real-server test robot_link_test's chains found this); one shut door defers it.
TEST_F(ExpectedPolicyTest, TheAttemptFloorIsPerDoorNotOnTheChainsProduct) {
    config.expected.idle_min_attempt_p = 0.0;  // the floor alone: no idle attempts
    const Timestamp now = monday_10am();
    lookup.fn = [](domain::DoorId, Timestamp) { return 0.4; };
    auto first = execute_task(1, {2.0, 4.0}, now - 5min);
    first.target_room = 1;
    auto second = execute_task(2, {12.0, 4.0}, now - 5min, 2, 1);
    second.target_room = 2;
    auto third = execute_task(3, {22.0, 4.0}, now - 5min, 2, 2);
    third.target_room = 3;
    const auto snap = snapshot(now, {first, second, third});
    const auto d = decide(now, snap);
    ASSERT_EQ(d.kind, DecisionKind::kExecute) << d.reason;
    EXPECT_EQ(d.offer->task_ids, (std::vector<domain::TaskId>{1, 2, 3}));
    EXPECT_LT(d.offer->inputs.possibility, 0.1);

    // One shut door on the way to the first goal defers it.
    lookup.fn = [](domain::DoorId door, Timestamp) { return door == 1 ? 0.05 : 0.4; };
    const auto shut = decide(now, snap);
    EXPECT_EQ(shut.kind, DecisionKind::kIdle) << shut.reason;
    EXPECT_EQ(shut.stats.deferred, 1u);

    // A shut room further on does not hold back the goals before it (they are done when the
    // attempt fails there), unless the floor is asked to cover the whole chain.
    lookup.fn = [](domain::DoorId door, Timestamp) { return door == 3 ? 0.05 : 0.4; };
    const auto later_shut = decide(now, snap);
    ASSERT_EQ(later_shut.kind, DecisionKind::kExecute) << later_shut.reason;
    EXPECT_EQ(later_shut.offer->task_ids, (std::vector<domain::TaskId>{1, 2, 3}));
    AllocatorConfig whole = config;
    whole.expected.floor_whole_chain = true;
    const auto whole_shut = decide(now, snap, whole);
    EXPECT_EQ(whole_shut.kind, DecisionKind::kIdle) << whole_shut.reason;
    EXPECT_EQ(whole_shut.stats.deferred, 1u);
}

TEST_F(ExpectedPolicyTest, AShutRoomWaitsUntilItsPredictionRisesAboveTheFloor) {
    config.expected.idle_min_attempt_p = 0.0;  // the floor alone: no idle attempts
    const Timestamp ten = monday_10am();
    const Timestamp noon = ten + 2h;
    lookup.fn = [noon](domain::DoorId door, Timestamp at) {
        if (door != kDoor) return 0.5;
        return at >= noon ? 0.3 : 0.02;
    };
    const auto snap = snapshot(ten, {task_in_room_2(1, ten - 5min)});
    const auto d = decide(ten, snap);
    EXPECT_EQ(d.kind, DecisionKind::kIdle) << d.reason;
    const TaskPlan* plan = plan_of(d, 1);
    ASSERT_NE(plan, nullptr);
    ASSERT_TRUE(plan->deferred);
    EXPECT_GE(door_arrival(plan->planned_start), noon);
    EXPECT_LT(door_arrival(plan->planned_start), noon + 2min);

    // The floor is a setting: at 0 the expected cost alone decides, and it sends the robot.
    AllocatorConfig no_floor = config;
    no_floor.expected.min_attempt_p = 0.0;
    no_floor.expected.outlook.horizon_s = 3600.0;  // no good window within the horizon
    EXPECT_EQ(decide(ten, snap, no_floor).kind, DecisionKind::kExecute);
}

// Gather by value (issue 18 item 7): with a task deferred behind a door the floor keeps shut,
// an idle robot gathers at that door (a look may release the task), not at the door eq. 3.3
// prefers. A door the prediction is sure is shut (p = 0) releases nothing, and the thesis
// policy gathers by eq. 3.3 alone.
TEST_F(ExpectedPolicyTest, AnIdleRobotLooksAtTheDoorATaskIsDeferredBehind) {
    config.expected.idle_min_attempt_p = 0.0;  // the floor alone: no idle attempts
    const Timestamp ten = monday_10am();
    double p_behind = 0.05;  // below the floor (0.1) all day: the task is deferred
    lookup.fn = [&p_behind](domain::DoorId door, Timestamp) {
        return door == kDoor ? p_behind : 0.5;
    };
    model.thresholds.gather_enabled = true;
    config.expected.gather_release_value = 1000.0;  // off by default
    auto snap = snapshot(ten, {task_in_room_2(1, ten - 5min)});
    // Eq. 3.3 prefers the staler door 1 (measured 4 h ago, its time term 0) to door 2 (2 h).
    snap.doors[0].last_update = ten - 4h;
    const auto d = decide(ten, snap);
    ASSERT_EQ(d.kind, DecisionKind::kGather) << d.reason;
    EXPECT_EQ(d.offer->goals.front().target_id, kDoor) << d.reason;
    EXPECT_LT(d.offer->terms.waiting, 0.0);

    AllocatorConfig thesis = config;
    thesis.policy = DispatchPolicy::kThesis;
    const auto t = decide(ten, snap, thesis);
    ASSERT_EQ(t.kind, DecisionKind::kGather) << t.reason;
    EXPECT_EQ(t.offer->goals.front().target_id, 1) << t.reason;

    AllocatorConfig off = config;
    off.expected.gather_release_value = 0.0;
    EXPECT_EQ(decide(ten, snap, off).offer->goals.front().target_id, 1);

    p_behind = 0.0;
    const auto sure = decide(ten, snap);
    ASSERT_EQ(sure.kind, DecisionKind::kGather) << sure.reason;
    EXPECT_EQ(sure.offer->goals.front().target_id, 1) << sure.reason;
}

// A deadline that can still be met lowers the attempt floor (to deadline_min_attempt_p), but a
// door just seen closed (p = 0 for the hold) stays below it: no deadline is met through it. A
// deadline already lost is no reason to hurry: the chain is treated as one without a deadline
// (before, it stayed "at risk" for ever and was sent into closed doors again and again).
TEST_F(ExpectedPolicyTest, ADeadlineLowersTheAttemptFloorOnlyWhileItCanBeMet) {
    config.expected.idle_min_attempt_p = 0.0;  // the floor alone: no idle attempts
    const Timestamp now = monday_10am();
    lookup.fn = [](domain::DoorId, Timestamp) { return 0.05; };  // below the floor (0.1)
    auto task = task_in_room_2(7, now - 30min);
    task.deadline = now + 4min;  // reachable: 60 s of travel, 120 s of slack
    const auto at_risk = decide(now, snapshot(now, {task}));
    ASSERT_EQ(at_risk.kind, DecisionKind::kExecute) << at_risk.reason;
    EXPECT_EQ(at_risk.offer->task_ids, (std::vector<domain::TaskId>{7}));

    const auto seen_closed = decide(now + 10s, found_closed(now, task));
    EXPECT_EQ(seen_closed.kind, DecisionKind::kIdle) << seen_closed.reason;
    EXPECT_EQ(seen_closed.stats.deferred, 1u);

    task.deadline = now - 10min;  // missed ten minutes ago
    const auto lost = decide(now, snapshot(now, {task}));
    EXPECT_EQ(lost.kind, DecisionKind::kIdle) << lost.reason;
    EXPECT_EQ(lost.stats.deferred, 1u);
}

// Idle attempts (ExpectedCostConfig::idle_min_attempt_p): a robot that would get nothing
// because every chain is deferred takes the best deferred chain whose doors all reach the idle
// floor at its arrival now; a door just seen closed (p = 0 while the hold lasts) is never
// tried, and a chain that can be offered normally always comes first.
TEST_F(ExpectedPolicyTest, AnIdleRobotTriesADeferredChainWithAFairChance) {
    const Timestamp now = monday_10am();
    lookup.fn = [](domain::DoorId door, Timestamp) { return door == kDoor ? 0.05 : 0.5; };
    const auto snap = snapshot(now, {task_in_room_2(7, now - 30min)});
    AllocatorConfig idle = config;
    idle.expected.idle_min_attempt_p = 0.02;

    AllocatorConfig off = config;
    off.expected.idle_min_attempt_p = 0.0;
    const auto without = decide(now, snap, off);  // below the floor (0.1): deferred, robot idles
    EXPECT_EQ(without.kind, DecisionKind::kIdle) << without.reason;
    EXPECT_EQ(without.stats.deferred, 1u);

    const auto with = decide(now, snap, idle);
    ASSERT_EQ(with.kind, DecisionKind::kExecute) << with.reason;
    EXPECT_EQ(with.offer->task_ids, (std::vector<domain::TaskId>{7}));
    EXPECT_EQ(with.stats.idle_attempt, 1u);
    EXPECT_NE(with.reason.find("idle attempt"), std::string::npos) << with.reason;
    EXPECT_NEAR(with.offer->inputs.possibility, 0.05, 1e-9);
    const TaskPlan* plan = plan_of(with, 7);
    ASSERT_NE(plan, nullptr);
    EXPECT_FALSE(plan->deferred);
    EXPECT_EQ(plan->planned_start, now);

    // Below the idle floor too: still deferred.
    AllocatorConfig high = idle;
    high.expected.idle_min_attempt_p = 0.06;
    EXPECT_EQ(decide(now, snap, high).kind, DecisionKind::kIdle);

    // A door just seen closed is not tried, idle or not.
    const auto closed = decide(now + 10s, found_closed(now, task_in_room_2(7, now - 30min)), idle);
    EXPECT_EQ(closed.kind, DecisionKind::kIdle) << closed.reason;

    // A chain offered normally (room 1's door at 0.5) wins over the idle attempt.
    auto other = execute_task(8, {2.0, 4.0}, now - 5min);
    other.target_room = 1;
    const auto both = decide(now, snapshot(now, {task_in_room_2(7, now - 30min), other}), idle);
    ASSERT_EQ(both.kind, DecisionKind::kExecute) << both.reason;
    EXPECT_EQ(both.offer->task_ids, (std::vector<domain::TaskId>{8}));
    EXPECT_EQ(both.stats.idle_attempt, 0u);
}

// The rank (ExpectedCostConfig::marginal_rank): a task behind a door with no good window
// within the horizon (p 0.3 all day, good_p 0.5) carries the horizon-long retry wait in its
// cost whenever it is tried. Ranked by its cost now it came last behind every likelier task and
// aging made it worse (its delay value multiplies that wait), so it waited until its door was
// seen open; ranked by what serving it now saves against a pass-over later, the old task goes
// first.
TEST_F(ExpectedPolicyTest, AnOldTaskBehindAnUncertainDoorIsNotStarvedByLikelierOnes) {
    const Timestamp now = monday_10am();
    lookup.fn = [](domain::DoorId door, Timestamp) { return door == kDoor ? 0.3 : 0.9; };
    auto fresh = execute_task(8, {2.0, 4.0}, now - 1min);  // room 1, likely open
    fresh.target_room = 1;
    const auto snap = snapshot(now, {task_in_room_2(7, now - 2h), fresh});

    const auto marginal = decide(now, snap);
    ASSERT_EQ(marginal.kind, DecisionKind::kExecute) << marginal.reason;
    EXPECT_EQ(marginal.offer->task_ids, (std::vector<domain::TaskId>{7})) << marginal.reason;

    AllocatorConfig absolute = config;
    absolute.expected.marginal_rank = false;
    const auto old = decide(now, snap, absolute);
    ASSERT_EQ(old.kind, DecisionKind::kExecute) << old.reason;
    EXPECT_EQ(old.offer->task_ids, (std::vector<domain::TaskId>{8})) << old.reason;

    // Equally old, the likelier one still goes first.
    auto old_likely = fresh;
    old_likely.created_at = now - 2h;
    const auto both_old = decide(now, snapshot(now, {task_in_room_2(7, now - 2h), old_likely}));
    ASSERT_EQ(both_old.kind, DecisionKind::kExecute) << both_old.reason;
    EXPECT_EQ(both_old.offer->task_ids, (std::vector<domain::TaskId>{8})) << both_old.reason;
}

TEST_F(ExpectedPolicyTest, BlindDefersNothing) {
    const Timestamp ten = monday_10am();
    lookup.fn = [ten](domain::DoorId door, Timestamp at) {
        return door == kDoor && at < ten ? 0.0 : 0.9;
    };
    model.execute.possibility = 0.0;  // the occupancy-blind strategy
    const auto d = decide(ten - 10min, snapshot(ten - 10min, {task_in_room_2(1, ten - 20min)}));
    ASSERT_EQ(d.kind, DecisionKind::kExecute) << d.reason;
    EXPECT_NEAR(d.offer->inputs.possibility, 0.5, 1e-9);
}

TEST(ExpectedCostTest, TermsAreRobotSeconds) {
    // T = 60, P = 0.5, D = 100, no deferral, v = 2.
    const auto t = expected_execute_cost({60.0, 0.5, 100.0, 0.0, 2.0});
    EXPECT_DOUBLE_EQ(t.time, 60.0);
    EXPECT_DOUBLE_EQ(t.possibility, 0.5 * (60.0 + 2.0 * 160.0));
    EXPECT_DOUBLE_EQ(t.waiting, 2.0 * 60.0);
    ExpectedCostConfig c;
    EXPECT_DOUBLE_EQ(delay_value_of(2, 0.0, c), 1.0);
    EXPECT_DOUBLE_EQ(delay_value_of(4, 0.0, c), 4.0);
    EXPECT_DOUBLE_EQ(delay_value_of(3, c.aging_s, c), 4.0);
}

TEST(ExpectedCostTest, PolicyNamesAndValidation) {
    EXPECT_EQ(dispatch_policy_from_string("thesis"), DispatchPolicy::kThesis);
    EXPECT_EQ(dispatch_policy_from_string("expected"), DispatchPolicy::kExpected);
    EXPECT_FALSE(dispatch_policy_from_string("greedy"));
    EXPECT_EQ(to_string(DispatchPolicy::kExpected), "expected");
    AllocatorConfig c;
    EXPECT_TRUE(validate(c).ok());
    c.expected.outlook.good_p = 1.5;
    EXPECT_FALSE(validate(c).ok());
    c = AllocatorConfig{};
    c.expected.priority_factor = 0.5;
    EXPECT_FALSE(validate(c).ok());
    c = AllocatorConfig{};
    c.expected.min_attempt_p = -0.1;
    EXPECT_FALSE(validate(c).ok());
}

TEST(DoorOutlookTest, WindowsAndNextGoodAreSlotAligned) {
    const Timestamp ten = monday_10am();
    FakeLookup lookup;
    lookup.fn = [ten](domain::DoorId, Timestamp at) {
        return (at >= ten && at < ten + 30min) ? 0.8 : 0.1;
    };
    OutlookConfig c;
    c.horizon_s = 3600.0;
    const DoorOutlook o(ten - 12min, lookup, {}, c, true);
    EXPECT_EQ(o.next_good(1, ten - 12min), ten);
    EXPECT_EQ(o.next_good(1, ten + 7min), ten + 7min);  // inside the window: at once
    EXPECT_FALSE(o.next_good(1, ten + 31min));           // none left in the horizon
    const auto w = o.windows(1);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].begin, ten);
    EXPECT_EQ(w[0].end, ten + 30min);
}


TEST(DoorOutlookTest, TheFirstSampleIsTakenNowNotAtTheStartOfItsStep) {
    // A predictor that keeps fresh observations (persistence): the door was seen closed at
    // 10:03, so from then on it predicts 0.02, before it 0.9. A decision at 10:04 falls in the
    // step sampled from 10:00; the sample must be the prediction at 10:04, not at 10:00, or a
    // robot is sent to the door just seen closed (the fast engine with --predictor persistence
    // and no observation hold: 2.28 failed trips per completed task before, 0.37 after).
    const Timestamp ten = monday_10am();
    FakeLookup lookup;
    lookup.fn = [ten](domain::DoorId, Timestamp at) { return at >= ten + 3min ? 0.02 : 0.9; };
    OutlookConfig c;
    c.horizon_s = 3600.0;
    c.observation_hold_s = 0.0;  // only the predictor knows what was seen
    const DoorOutlook o(ten + 4min, lookup, {}, c, true);
    EXPECT_FALSE(o.next_at_least(1, ten + 4min, 0.1));
    EXPECT_LT(o.max_p(1), 0.1);
    EXPECT_TRUE(o.windows(1).empty());
    // Later samples stay on their step starts (slot-aligned): decided at 09:58, the 10:00
    // sample (0.9) stands for 10:00-10:05, the 10:05 one (0.02) from then on.
    const DoorOutlook earlier(ten - 2min, lookup, {}, c, true);
    EXPECT_EQ(earlier.next_at_least(1, ten - 2min, 0.5), ten - 2min);
    EXPECT_EQ(earlier.next_at_least(1, ten + 1min, 0.5), ten + 1min);
    EXPECT_FALSE(earlier.next_at_least(1, ten + 6min, 0.5));
}

}  // namespace
}  // namespace roomwise::allocator
