#include "services/robot_sessions.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <vector>

#include "allocator/allocator.hpp"
#include "domain/clock.hpp"
#include "fakes.hpp"
#include "service_fakes.hpp"

namespace roomwise::services {
namespace {

using namespace std::chrono_literals;
using allocator::testing::FakeEstimator;
using allocator::testing::FakeLookup;
using allocator::testing::monday_10am;
using domain::Point2;
using domain::TaskStatus;
using testing::FakeFleetEvents;
using testing::FakePlanner;
using testing::RacingTaskStore;
using testing::corridor;

class RobotSessionsTest : public ::testing::Test {
protected:
    RobotSessionsTest() { make(RobotSessions::Options{120.0, 2.0}); }

    void make(RobotSessions::Options options) {
        Dispatcher::Options d;
        d.lease = 120s;
        d.snapshot_max_age = 0ms;
        dispatcher = std::make_unique<Dispatcher>(
            store, allocator_, planner, building, clock, [] { return domain::CostModel{}; }, d);
        sessions = std::make_unique<RobotSessions>(*dispatcher, store, events, clock, options);
    }
    domain::TaskId add_task(Point2 target) {
        auto t = store.create_execute_task({target, std::nullopt, 3, {}, {}, "t"},
                                           clock.now() - 1min);
        EXPECT_TRUE(t.ok()) << t.status();
        return t.ok() ? t->id : 0;
    }
    /// Claims `ids` as one chain for `robot` directly in the store (as another server would).
    std::vector<domain::Task> claim(const std::string& robot, std::vector<domain::TaskId> ids) {
        auto r = store.inner.claim_execute(robot, ids, clock.now(), 120s);
        EXPECT_TRUE(r.ok()) << r.status();
        return r.ok() ? *r : std::vector<domain::Task>{};
    }
    domain::Task reread(domain::TaskId id) {
        auto t = store.inner.get(id);
        EXPECT_TRUE(t.ok()) << t.status();
        return t.ok() ? *t : domain::Task{};
    }
    static RobotSession session(const std::string& robot) {
        RobotSession s;
        s.robot_id = robot;
        return s;
    }
    static RobotResult result_of(const std::vector<domain::Task>& chain, bool succeeded,
                                 int reached, const std::string& description) {
        RobotResult r;
        for (const auto& t : chain) {
            r.task_ids.push_back(t.id);
            r.odometry.push_back(std::nullopt);
        }
        r.attempt_token = chain.empty() ? 0 : chain.front().attempt_token;
        r.succeeded = succeeded;
        r.goals_reached = reached;
        r.description = description;
        return r;
    }

    domain::Building building = corridor();
    domain::ManualClock clock{monday_10am()};
    FakeEstimator estimator;
    FakeLookup lookup;
    FakePlanner planner;
    RacingTaskStore store{building};
    FakeFleetEvents events;
    allocator::Allocator allocator_{building, estimator, lookup};
    std::unique_ptr<Dispatcher> dispatcher;
    std::unique_ptr<RobotSessions> sessions;
};

TEST(TaskEnding, AChainFailingAtAGoalSucceedsTheReachedFailsItAndHandsBackTheRest) {
    RobotResult r;
    r.task_ids = {1, 2, 3};
    r.succeeded = false;
    r.goals_reached = 1;
    r.description = "door closed";
    const auto reached = ending_of(r, 0);
    EXPECT_EQ(reached.outcome, TaskOutcome::kSucceeded);
    const auto failed = ending_of(r, 1);
    EXPECT_EQ(failed.outcome, TaskOutcome::kFailed);
    EXPECT_EQ(failed.reason, "door closed");
    const auto rest = ending_of(r, 2);
    EXPECT_EQ(rest.outcome, TaskOutcome::kFailed);
    EXPECT_EQ(rest.reason, "not attempted: an earlier goal failed (door closed)");

    // Stopped by a cancel: the unreached ones go back to the queue (failed), not to Canceled.
    r.description = "canceled";
    EXPECT_EQ(ending_of(r, 0).outcome, TaskOutcome::kSucceeded);
    for (std::size_t i : {1U, 2U}) {
        EXPECT_EQ(ending_of(r, i).outcome, TaskOutcome::kFailed);
        EXPECT_EQ(ending_of(r, i).reason,
                  "not attempted: the robot's assignment was stopped by a cancel");
    }

    // A negative goal count (a robot's bug) reads as none reached: the first task failed with
    // the robot's reason, not "not attempted" (the what-if engine's copy of the rule said so).
    r.goals_reached = -1;
    r.description = "door closed";
    EXPECT_EQ(ending_of(r, 0).reason, "door closed");
    EXPECT_EQ(ending_of(r, 1).reason, "not attempted: an earlier goal failed (door closed)");
    EXPECT_EQ(chain_task_outcome(false, "door closed", -1, 0).reason, "door closed");

    r.succeeded = true;
    r.description = "done";
    for (std::size_t i : {0U, 1U, 2U}) {
        EXPECT_EQ(ending_of(r, i).outcome, TaskOutcome::kSucceeded);
        EXPECT_EQ(ending_of(r, i).reason, "done");
    }
}

TEST(EffectiveLease, ASpedUpSimulationLeasesAtLeastFiveWallSeconds) {
    auto at = [](double speed) { return domain::ManualClock(monday_10am(), speed); };
    EXPECT_DOUBLE_EQ(effective_lease_seconds(120.0, at(1.0)), 120.0);
    EXPECT_DOUBLE_EQ(effective_lease_seconds(120.0, at(10.0)), 120.0);  // 12 s wall: enough
    EXPECT_DOUBLE_EQ(effective_lease_seconds(120.0, at(100.0)), 500.0);  // 5 s wall
    EXPECT_DOUBLE_EQ(effective_lease_seconds(60.0, at(0.5)), 60.0);
}

TEST(NoTaskAfter, AStoreAwayIsRetriedSoonerThanOtherErrors) {
    EXPECT_DOUBLE_EQ(no_task_after(absl::UnavailableError("db down")).retry_after_s, 2.0);
    const auto other = no_task_after(absl::InternalError("bug"));
    EXPECT_DOUBLE_EQ(other.retry_after_s, 5.0);
    EXPECT_EQ(other.reason, "bug");
    EXPECT_FALSE(other.assignment);
}

TEST_F(RobotSessionsTest, AReconnectKeepsHeldTasksAndReleasesTheOthers) {
    const auto kept = add_task({3.0, 0.0});
    const auto dropped = add_task({5.0, 0.0});
    const auto others = add_task({7.0, 0.0});
    claim("r1", {kept, dropped});
    claim("r2", {others});
    auto s = session("r1");
    // The robot restarted holding only `kept`, and says it holds r2's task as well.
    const auto held = sessions->hello(s, {kept, others});
    EXPECT_EQ(held, std::vector<domain::TaskId>{kept});
    EXPECT_EQ(reread(kept).status, TaskStatus::kRunning);
    const auto released = reread(dropped);
    EXPECT_EQ(released.status, TaskStatus::kPending);  // back in the queue
    EXPECT_EQ(released.attempts, 1);
    EXPECT_EQ(released.last_error, "robot reconnected without the task");
    EXPECT_EQ(reread(others).robot_id, "r2");  // not the reconnecting robot's to keep
    EXPECT_EQ(reread(others).status, TaskStatus::kRunning);

    clock.advance(1s);
    sessions->welcomed(s);
    ASSERT_EQ(store.renewals.size(), 1U);  // forced, whatever was renewed before
    EXPECT_EQ(store.renewals[0].second, clock.now() + 120s);
    EXPECT_EQ(store.inner.lease_expires_at(kept), clock.now() + 120s);
    ASSERT_EQ(events.seen.size(), 1U);
    EXPECT_TRUE(events.seen[0].connected);
}

TEST_F(RobotSessionsTest, AReconnectHoldingNothingReleasesEverything) {
    const auto a = add_task({3.0, 0.0});
    claim("r1", {a});
    auto s = session("r1");
    EXPECT_TRUE(sessions->hello(s, {}).empty());
    EXPECT_EQ(reread(a).status, TaskStatus::kPending);
}

TEST_F(RobotSessionsTest, ATaskRequestHandsOutAndALostClaimRaceMovesOn) {
    const auto near = add_task({3.0, 0.0});
    const auto far = add_task({20.0, 0.0});
    store.lose_claims_to("other", clock);
    auto s = session("r1");
    auto answer = sessions->request_task(s, 77.0, {1.0, 0.0, 0.5});
    ASSERT_TRUE(answer.ok()) << answer.status();
    ASSERT_TRUE(answer->assignment) << answer->reason;
    EXPECT_EQ(answer->assignment->tasks.front().id, far);
    EXPECT_EQ(reread(near).robot_id, "other");
    EXPECT_EQ(s.current_task, far);
    EXPECT_DOUBLE_EQ(s.battery_pct, 77.0);
    EXPECT_DOUBLE_EQ(s.pose.yaw_rad, 0.5);
}

TEST_F(RobotSessionsTest, AnIdleAnswerWaitsAtLeastTheWallFloor) {
    make(RobotSessions::Options{120.0, 100.0});
    add_task({3.0, 0.0});
    store.lose_claims_to("other", clock, /*every=*/true);
    auto s = session("r1");
    auto answer = sessions->request_task(s, 80.0, {1.0, 0.0, 0.0});
    ASSERT_TRUE(answer.ok()) << answer.status();
    EXPECT_FALSE(answer->assignment);
    EXPECT_FALSE(answer->reason.empty());
    EXPECT_DOUBLE_EQ(answer->retry_after_s, 100.0);  // the allocator's own retry is shorter
    EXPECT_EQ(s.current_task, std::nullopt);
}

TEST_F(RobotSessionsTest, LeasesAreRenewedAQuarterLeaseApartAndExpireWithoutRenewal) {
    const auto id = add_task({3.0, 0.0});
    auto s = session("r1");
    auto answer = sessions->request_task(s, 80.0, {1.0, 0.0, 0.0});
    ASSERT_TRUE(answer.ok() && answer->assignment);
    ASSERT_EQ(s.current_task, id);
    sessions->state(s, id);  // first renewal
    ASSERT_EQ(store.renewals.size(), 1U);
    clock.advance(29s);
    sessions->state(s, id);  // younger than a quarter of 120 s: skipped
    EXPECT_EQ(store.renewals.size(), 1U);
    clock.advance(2s);
    sessions->state(s, id);
    ASSERT_EQ(store.renewals.size(), 2U);
    EXPECT_EQ(store.inner.lease_expires_at(id), clock.now() + 120s);

    // The robot goes silent: just before the lease ends the task is still its, then it is not.
    clock.advance(119s);
    ASSERT_TRUE(store.requeue_expired_leases(clock.now()).ok());
    EXPECT_EQ(reread(id).status, TaskStatus::kRunning);
    clock.advance(2s);
    auto n = store.requeue_expired_leases(clock.now());
    ASSERT_TRUE(n.ok());
    EXPECT_EQ(*n, 1);
    EXPECT_EQ(reread(id).status, TaskStatus::kPending);
}

TEST_F(RobotSessionsTest, ARobotHoldingNothingRenewsNothing) {
    auto s = session("r1");
    sessions->state(s, std::nullopt);
    clock.advance(60s);
    sessions->state(s, std::nullopt);
    EXPECT_TRUE(store.renewals.empty());
    EXPECT_EQ(events.heartbeats.size(), 2U);  // presence is noted, batched
    EXPECT_TRUE(events.seen.empty());
}

TEST_F(RobotSessionsTest, AChainResultFinishesTheReachedAndRequeuesTheRest) {
    const auto a = add_task({3.0, 0.0});
    const auto b = add_task({5.0, 0.0});
    const auto c = add_task({7.0, 0.0});
    const auto chain = claim("r1", {a, b, c});
    auto s = session("r1");
    s.current_task = a;
    auto r = result_of(chain, false, 1, "door closed");
    r.odometry[0] = domain::TaskOdometry{4.0, 0.5, 6.0};
    sessions->result(s, r);
    const auto done = reread(a);
    EXPECT_EQ(done.status, TaskStatus::kRanToCompletion);
    ASSERT_TRUE(done.odometry);
    EXPECT_DOUBLE_EQ(done.odometry->distance_m, 4.0);
    EXPECT_EQ(reread(b).status, TaskStatus::kPending);
    EXPECT_EQ(reread(b).last_error, "door closed");
    EXPECT_EQ(reread(c).last_error, "not attempted: an earlier goal failed (door closed)");
    EXPECT_EQ(s.current_task, std::nullopt);
    EXPECT_TRUE(s.unrecorded_results.empty());
}

TEST_F(RobotSessionsTest, AResultForAnotherRobotsOrAnExpiredAttemptIsIgnored) {
    const auto id = add_task({3.0, 0.0});
    const auto first = claim("r1", {id});
    // r1's lease expires, r2 gets the task: r1's late result must not finish it.
    clock.advance(121s);
    ASSERT_TRUE(store.requeue_expired_leases(clock.now()).ok());
    clock.advance(1h);  // past the back-off
    const auto second = claim("r2", {id});
    auto s1 = session("r1");
    sessions->result(s1, result_of(first, true, 1, ""));
    EXPECT_EQ(reread(id).status, TaskStatus::kRunning);
    EXPECT_EQ(reread(id).robot_id, "r2");
    EXPECT_TRUE(s1.unrecorded_results.empty());  // ignored, not kept for later
    // r2 with the first attempt's token: stale, not applied.
    auto s2 = session("r2");
    sessions->result(s2, result_of(first, true, 1, ""));
    EXPECT_EQ(reread(id).status, TaskStatus::kRunning);
    sessions->result(s2, result_of(second, true, 1, ""));
    EXPECT_EQ(reread(id).status, TaskStatus::kRanToCompletion);
}

TEST_F(RobotSessionsTest, AResultThatCannotBeStoredIsKeptOnceAndStoredLater) {
    const auto id = add_task({3.0, 0.0});
    const auto chain = claim("r1", {id});
    auto s = session("r1");
    s.current_task = id;
    store.away = true;
    EXPECT_THROW(sessions->result(s, result_of(chain, true, 1, "")), std::runtime_error);
    EXPECT_THROW(sessions->result(s, result_of(chain, true, 1, "")), std::runtime_error);  // resent
    EXPECT_EQ(s.unrecorded_results.size(), 1U);
    store.away = false;
    sessions->state(s, std::nullopt);  // the next message stores it
    EXPECT_TRUE(s.unrecorded_results.empty());
    EXPECT_EQ(reread(id).status, TaskStatus::kRanToCompletion);
}

TEST_F(RobotSessionsTest, KeptResultsAreBoundedOldestDropped) {
    auto s = session("r1");
    store.away = true;
    for (std::int64_t token = 1; token <= 20; ++token) {
        RobotResult r;
        r.task_ids = {token};
        r.attempt_token = token;
        r.succeeded = true;
        EXPECT_THROW(sessions->result(s, r), std::runtime_error);
    }
    ASSERT_EQ(s.unrecorded_results.size(), RobotSessions::kMaxUnrecordedResults);
    EXPECT_EQ(s.unrecorded_results.front().attempt_token, 5);
    EXPECT_EQ(s.unrecorded_results.back().attempt_token, 20);
}

TEST_F(RobotSessionsTest, ATaskRequestStoresKeptResultsFirstAndAStoreAwayThrows) {
    const auto id = add_task({3.0, 0.0});
    const auto chain = claim("r1", {id});
    auto s = session("r1");
    store.away = true;
    EXPECT_THROW(sessions->result(s, result_of(chain, true, 1, "")), std::runtime_error);
    EXPECT_THROW((void)sessions->request_task(s, 80.0, {1.0, 0.0, 0.0}), std::runtime_error);
    store.away = false;
    auto answer = sessions->request_task(s, 80.0, {1.0, 0.0, 0.0});
    ASSERT_TRUE(answer.ok()) << answer.status();
    EXPECT_EQ(reread(id).status, TaskStatus::kRanToCompletion);
}

TEST_F(RobotSessionsTest, ADisconnectIsRecordedAndAStoreAwayIgnored) {
    auto s = session("r1");
    s.current_task = 42;
    s.battery_pct = 55.0;
    sessions->disconnected(s);
    ASSERT_EQ(events.seen.size(), 1U);
    EXPECT_FALSE(events.seen[0].connected);
    EXPECT_EQ(events.seen[0].task, 42);
    EXPECT_DOUBLE_EQ(events.seen[0].battery_pct, 55.0);
    events.throw_on_seen = true;
    EXPECT_NO_THROW(sessions->disconnected(s));
}

TEST_F(RobotSessionsTest, ObservedKeepsWhatWasNotReported) {
    auto s = session("r1");
    RobotSessions::observed(s, 40.0, std::nullopt);
    RobotSessions::observed(s, std::nullopt, domain::Pose2{2.0, 3.0, 0.0});
    EXPECT_DOUBLE_EQ(s.battery_pct, 40.0);
    EXPECT_DOUBLE_EQ(s.pose.x_m, 2.0);
}

}  // namespace
}  // namespace roomwise::services
