#include "services/dispatcher.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "allocator/allocator.hpp"
#include "domain/clock.hpp"
#include "fakes.hpp"
#include "memory/memory_task_store.hpp"
#include "service_fakes.hpp"

namespace roomwise::services {
namespace {

using namespace std::chrono_literals;
using allocator::DecisionKind;
using allocator::testing::FakeEstimator;
using allocator::testing::FakeLookup;
using allocator::testing::monday_10am;
using domain::Point2;
using domain::TaskStatus;
using testing::FakePlanner;
using testing::RacingTaskStore;
using testing::corridor;

class DispatcherTest : public ::testing::Test {
protected:
    DispatcherTest() {
        Dispatcher::Options options;
        options.lease = 120s;
        options.snapshot_max_age = 0ms;
        dispatcher = std::make_unique<Dispatcher>(
            store, allocator_, planner, building, clock, [] { return domain::CostModel{}; },
            options);
    }

    domain::TaskId add_task(Point2 target, int priority = 3) {
        auto t = store.create_execute_task({target, std::nullopt, priority, {}, {}, "t"},
                                           clock.now() - 1min);
        EXPECT_TRUE(t.ok()) << t.status();
        return t.ok() ? t->id : 0;
    }
    static domain::TaskRequest request(const std::string& robot, Point2 at = {1.0, 0.0}) {
        return domain::TaskRequest{robot, 80.0, domain::Pose2{at.x_m, at.y_m, 0.0}};
    }

    domain::Building building = corridor();
    domain::ManualClock clock{monday_10am()};
    FakeEstimator estimator;
    FakeLookup lookup;
    FakePlanner planner;
    RacingTaskStore store{building};
    allocator::Allocator allocator_{building, estimator, lookup};
    std::unique_ptr<Dispatcher> dispatcher;
};

TEST_F(DispatcherTest, HandsOutTheBestTaskClaimedInTheStoreWithItsPath) {
    const auto near = add_task({3.0, 0.0});
    add_task({40.0, 0.0});
    auto a = dispatcher->request_task(request("r1"));
    ASSERT_TRUE(a.ok()) << a.status();
    ASSERT_EQ(a->kind, DecisionKind::kExecute) << a->explanation;
    ASSERT_FALSE(a->tasks.empty());
    EXPECT_EQ(a->tasks.front().id, near);
    const auto stored = store.get(near);
    ASSERT_TRUE(stored.ok());
    EXPECT_EQ(stored->status, TaskStatus::kRunning);
    EXPECT_EQ(stored->robot_id, "r1");
    EXPECT_EQ(a->attempt_token, stored->attempt_token);
    EXPECT_EQ(store.inner.lease_expires_at(near), clock.now() + 120s);
    EXPECT_EQ(planner.calls, 1);
    EXPECT_FALSE(a->path.empty());
    EXPECT_EQ(a->goals.size(), a->goal_doors.size());
}

TEST_F(DispatcherTest, APlanningFailureStillHandsTheTaskOut) {
    const auto id = add_task({3.0, 0.0});
    planner.fail = true;
    auto a = dispatcher->request_task(request("r1"));
    ASSERT_TRUE(a.ok()) << a.status();
    ASSERT_EQ(a->kind, DecisionKind::kExecute) << a->explanation;
    EXPECT_EQ(a->tasks.front().id, id);
    EXPECT_TRUE(a->path.empty());  // the robot navigates goal to goal
}

TEST_F(DispatcherTest, ALostClaimRaceMovesToTheNextTask) {
    const auto near = add_task({3.0, 0.0});
    const auto far = add_task({20.0, 0.0});
    store.lose_claims_to("other", clock);  // another server wins the first choice
    auto a = dispatcher->request_task(request("r1"));
    ASSERT_TRUE(a.ok()) << a.status();
    ASSERT_EQ(a->kind, DecisionKind::kExecute) << a->explanation;
    ASSERT_EQ(a->tasks.size(), 1u);
    EXPECT_EQ(a->tasks.front().id, far);
    EXPECT_EQ(store.get(near)->robot_id, "other");
    EXPECT_EQ(store.get(far)->robot_id, "r1");
    EXPECT_GE(store.claims_tried, 2);
}

TEST_F(DispatcherTest, WhenEveryClaimIsLostTheRobotIdlesAndRetriesSoon) {
    add_task({3.0, 0.0});
    store.lose_claims_to("other", clock, /*every=*/true);
    auto a = dispatcher->request_task(request("r1"));
    ASSERT_TRUE(a.ok()) << a.status();
    EXPECT_EQ(a->kind, DecisionKind::kIdle);
    EXPECT_TRUE(a->tasks.empty());
    EXPECT_LE(a->retry_after, 30s);
    EXPECT_EQ(planner.calls, 0);
}

TEST_F(DispatcherTest, AnExpiredLeaseHandsTheTaskToTheNextRobot) {
    const auto id = add_task({3.0, 0.0});
    auto first = dispatcher->request_task(request("r1"));
    ASSERT_TRUE(first.ok());
    ASSERT_EQ(first->kind, DecisionKind::kExecute) << first->explanation;
    // Nothing left for r2 while r1 holds it.
    auto none = dispatcher->request_task(request("r2"));
    ASSERT_TRUE(none.ok());
    EXPECT_EQ(none->kind, DecisionKind::kIdle) << none->explanation;

    clock.advance(121s);  // r1 went silent: its lease ended
    ASSERT_EQ(*store.requeue_expired_leases(clock.now()), 1);
    // Back-off: not before 30 s after the expiry.
    auto early = dispatcher->request_task(request("r2"));
    ASSERT_TRUE(early.ok());
    EXPECT_EQ(early->kind, DecisionKind::kIdle) << early->explanation;
    clock.advance(31s);
    auto second = dispatcher->request_task(request("r2"));
    ASSERT_TRUE(second.ok()) << second.status();
    ASSERT_EQ(second->kind, DecisionKind::kExecute) << second->explanation;
    EXPECT_EQ(second->tasks.front().id, id);
    EXPECT_NE(second->attempt_token, first->attempt_token);
    // r1's late result is stale.
    EXPECT_TRUE(absl::IsFailedPrecondition(store
                                               .record_result(id, first->attempt_token,
                                                              TaskOutcome::kSucceeded, "",
                                                              clock.now(), std::nullopt)
                                               .status()));
    EXPECT_EQ(store.get(id)->attempts, 1);
}

TEST_F(DispatcherTest, ALowBatteryClaimsTheStation) {
    add_task({3.0, 0.0});
    auto r = request("r1");
    r.battery_pct = 5.0;
    auto a = dispatcher->request_task(r);
    ASSERT_TRUE(a.ok()) << a.status();
    ASSERT_EQ(a->kind, DecisionKind::kCharging) << a->explanation;
    EXPECT_EQ(a->station, 1);
    const auto snap = store.load_snapshot();
    EXPECT_EQ(snap.stations.front().status, domain::StationStatus::kReserved);
    EXPECT_EQ(snap.stations.front().robot_id, "r1");
}

TEST_F(DispatcherTest, TheExpectedPolicysPlansArePostedAndAClaimedTaskLosesItsPlan) {
    allocator::AllocatorConfig config;
    config.policy = allocator::DispatchPolicy::kExpected;
    allocator::Allocator expected{building, estimator, lookup, config};
    PlanBoard board;
    Dispatcher::Options options;
    options.snapshot_max_age = 0ms;
    Dispatcher planning(store, expected, planner, building, clock,
                        [] { return domain::CostModel{}; }, options, &board);
    const auto near = add_task({3.0, 0.0});
    const auto far = add_task({40.0, 0.0});
    auto a = planning.request_task(request("r1"));
    ASSERT_TRUE(a.ok()) << a.status();
    ASSERT_EQ(a->kind, DecisionKind::kExecute) << a->explanation;
    ASSERT_EQ(a->tasks.front().id, near);
    // The task handed out has no plan any more; the one left pending shows the decision's.
    EXPECT_FALSE(board.plan_for(*store.get(near)));
    const auto plan = board.plan_for(*store.get(far));
    ASSERT_TRUE(plan);
    EXPECT_EQ(plan->planned_at, clock.now());
    EXPECT_EQ(plan->plan.task_id, far);
    EXPECT_GE(plan->plan.eta, plan->plan.planned_start);
    EXPECT_GT(plan->plan.p_success, 0.0);
    EXPECT_EQ(board.size(), 1u);

    // The thesis policy plans nothing: the dispatcher over it posts no plans.
    PlanBoard thesis_board;
    Dispatcher thesis(store, allocator_, planner, building, clock,
                      [] { return domain::CostModel{}; }, options, &thesis_board);
    add_task({5.0, 0.0});
    ASSERT_TRUE(thesis.request_task(request("r2")).ok());
    EXPECT_EQ(thesis_board.size(), 0u);
}

TEST_F(DispatcherTest, WithTheFleetAssignmentOnTheBoardKnowsWhenEachRobotIsFree) {
    allocator::AllocatorConfig config;
    config.policy = allocator::DispatchPolicy::kExpected;
    config.expected.fleet.enabled = true;
    allocator::Allocator fleet_allocator{building, estimator, lookup, config};
    Dispatcher::Options options;
    options.snapshot_max_age = 0ms;
    Dispatcher fleet(store, fleet_allocator, planner, building, clock,
                     [] { return domain::CostModel{}; }, options);
    add_task({3.0, 0.0});
    auto a = fleet.request_task(request("r1", {1.0, 0.0}));
    ASSERT_TRUE(a.ok()) << a.status();
    ASSERT_EQ(a->kind, DecisionKind::kExecute) << a->explanation;
    // r1 is free at its goal when it gets there (2 m at 1 m/s).
    auto others = fleet.fleet().others("r2", clock.now());
    ASSERT_EQ(others.size(), 1u);
    EXPECT_EQ(others[0].robot_id, "r1");
    EXPECT_EQ(others[0].position, (Point2{3.0, 0.0}));
    EXPECT_EQ(others[0].free_at, a->goals.back().expected_arrival);
    EXPECT_GT(others[0].free_at, clock.now());
    // r2 finds nothing to do: it is free where it stands when it asks again.
    auto idle = fleet.request_task(request("r2", {7.0, 0.0}));
    ASSERT_TRUE(idle.ok()) << idle.status();
    ASSERT_EQ(idle->kind, DecisionKind::kIdle) << idle->explanation;
    others = fleet.fleet().others("r1", clock.now());
    ASSERT_EQ(others.size(), 1u);
    EXPECT_EQ(others[0].robot_id, "r2");
    EXPECT_EQ(others[0].position, (Point2{7.0, 0.0}));
    EXPECT_EQ(others[0].free_at, clock.now() + idle->retry_after);
    // A robot sent to charge is away.
    auto low = request("r2", {7.0, 0.0});
    low.battery_pct = 5.0;
    auto charging = fleet.request_task(low);
    ASSERT_TRUE(charging.ok()) << charging.status();
    ASSERT_EQ(charging->kind, DecisionKind::kCharging) << charging->explanation;
    EXPECT_TRUE(fleet.fleet().others("r1", clock.now()).empty());
    // The default dispatcher (switch off) keeps no board.
    add_task({5.0, 0.0});
    ASSERT_TRUE(dispatcher->request_task(request("r3")).ok());
    EXPECT_EQ(dispatcher->fleet().size(), 0u);
}

TEST(FleetBoardTest, DropsRobotsLongPastTheirFreeTime) {
    const auto t0 = monday_10am();
    FleetBoard board(120s);
    board.free_at("r1", {1.0, 2.0}, t0);
    board.free_at("r2", {3.0, 4.0}, t0 + 10min);
    EXPECT_EQ(board.others("r3", t0 + 2min).size(), 2u);
    const auto later = board.others("r3", t0 + 2min + 1s);
    ASSERT_EQ(later.size(), 1u);
    EXPECT_EQ(later[0].robot_id, "r2");
    EXPECT_EQ(board.others("r2", t0).size(), 1u);  // never the requester itself
    board.away("r2");
    EXPECT_TRUE(board.others("r3", t0).size() == 1u && board.others("r3", t0)[0].robot_id == "r1");
}

TEST_F(DispatcherTest, SnapshotAgeAndStageLatenciesFollowTheInjectedSteadyClock) {
    // A steady clock that moves only when the test moves it.
    domain::SteadyTime steady{};
    Dispatcher::Options options;
    options.snapshot_max_age = 100ms;
    options.steady = [&] { return steady; };
    Dispatcher timed(store, allocator_, planner, building, clock, [] { return domain::CostModel{}; },
                     options);
    // Nothing to do: an idle answer changes nothing in the store, so only age forces a load.
    ASSERT_TRUE(timed.request_task(request("r1")).ok());
    ASSERT_TRUE(timed.request_task(request("r2")).ok());
    EXPECT_EQ(store.snapshot_loads, 1);  // the second request reused the first's snapshot
    steady += 99ms;
    ASSERT_TRUE(timed.request_task(request("r3")).ok());
    EXPECT_EQ(store.snapshot_loads, 1);
    steady += 2ms;  // 101 ms after the load started: too old
    ASSERT_TRUE(timed.request_task(request("r4")).ok());
    EXPECT_EQ(store.snapshot_loads, 2);
    // The stages are timed on the same clock, which did not move during a request.
    EXPECT_EQ(timed.stages().decide.count(), 4U);
    EXPECT_DOUBLE_EQ(timed.stages().decide.sum_seconds(), 0.0);
    EXPECT_DOUBLE_EQ(timed.stages().snapshot.sum_seconds(), 0.0);
}

}  // namespace
}  // namespace roomwise::services
