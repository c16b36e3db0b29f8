#include "services/housekeeping.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "domain/clock.hpp"
#include "fakes.hpp"
#include "service_fakes.hpp"

namespace roomwise::services {
namespace {

using namespace std::chrono_literals;
using allocator::testing::monday_10am;
using domain::TaskStatus;
using testing::FakeEnvironmentStore;
using testing::FakeFleetEvents;
using testing::RacingTaskStore;

domain::Building one_door() {
    domain::Building b;
    b.name = "one door";
    b.rooms = {{1, "office", "office", 0, 5, 0, 5}};
    b.doors = {{1, "office door", {2.5, 5.5}, 1, 0.8}};
    return b;
}

class HousekeepingTest : public ::testing::Test {
protected:
    domain::Building building = one_door();
    domain::ManualClock clock{monday_10am()};
    RacingTaskStore store{building};
    FakeFleetEvents events;
    FakeEnvironmentStore robots;
    Housekeeping housekeeping{store, events, robots, clock, Housekeeping::Options{}};
};

TEST_F(HousekeepingTest, ARoundReleasesExpiredLeasesFlushesHeartbeatsAndMarksSilentRobots) {
    auto t = store.create_execute_task({{1.0, 1.0}, 1, 3, {}, {}, "t"}, clock.now());
    ASSERT_TRUE(t.ok()) << t.status();
    ASSERT_TRUE(store.claim_execute("r1", std::vector{t->id}, clock.now(), 60s).ok());
    auto gather = store.create_and_claim_gather("r2", 1, clock.now(), 60s);
    ASSERT_TRUE(gather.ok()) << gather.status();

    EXPECT_FALSE(housekeeping.ready());  // before the first round
    clock.advance(59s);
    EXPECT_TRUE(housekeeping.run_once());
    EXPECT_EQ(store.get(t->id)->status, TaskStatus::kRunning);
    clock.advance(2s);
    EXPECT_TRUE(housekeeping.run_once());
    EXPECT_TRUE(housekeeping.ready());
    EXPECT_EQ(store.get(t->id)->status, TaskStatus::kPending);   // back in the queue
    EXPECT_EQ(store.get(gather->id)->status, TaskStatus::kError);  // its door freed
    EXPECT_FALSE(store.load_snapshot().doors[0].is_used);

    EXPECT_EQ(events.flushes, 2);
    ASSERT_EQ(robots.stale_cutoffs.size(), 2U);
    EXPECT_EQ(robots.stale_cutoffs.back(), clock.now() - 30s);
}

TEST_F(HousekeepingTest, SilenceIsMeasuredInWallTimeAtAnySpeed) {
    domain::ManualClock fast(monday_10am(), 10.0);  // a simulation at 10x
    Housekeeping h{store, events, robots, fast, Housekeeping::Options{}};
    EXPECT_EQ(h.stale_before(fast.now()), fast.now() - 300s);  // 30 wall s at 10x
    ASSERT_TRUE(h.run_once());
    ASSERT_EQ(robots.stale_cutoffs.size(), 1U);
    EXPECT_EQ(robots.stale_cutoffs[0], fast.now() - 300s);
}

TEST_F(HousekeepingTest, AStoreAwayIsNotReadyAndSkipsTheRestOfTheRound) {
    ASSERT_TRUE(housekeeping.run_once());
    store.away = true;
    EXPECT_FALSE(housekeeping.run_once());
    EXPECT_FALSE(housekeeping.ready());
    EXPECT_EQ(events.flushes, 1);  // only the first round's
    EXPECT_EQ(robots.stale_cutoffs.size(), 1U);
    store.away = false;
    EXPECT_TRUE(housekeeping.run_once());
    EXPECT_TRUE(housekeeping.ready());
}

TEST_F(HousekeepingTest, AFailedHeartbeatWriteOrStaleMarkIsNotReady) {
    events.throw_on_flush = true;
    EXPECT_FALSE(housekeeping.run_once());
    EXPECT_TRUE(robots.stale_cutoffs.empty());  // not reached
    events.throw_on_flush = false;
    robots.throw_on_stale = true;
    EXPECT_FALSE(housekeeping.run_once());
    EXPECT_EQ(robots.stale_cutoffs.size(), 1U);
    robots.throw_on_stale = false;
    EXPECT_TRUE(housekeeping.run_once());
}

}  // namespace
}  // namespace roomwise::services
