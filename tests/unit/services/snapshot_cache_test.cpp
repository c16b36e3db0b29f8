// SnapshotCache without a database: a counting loader, a version counter and a manual clock.
#include "services/snapshot_cache.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <stdexcept>
#include <thread>

namespace roomwise::services {
namespace {

using namespace std::chrono_literals;
using Time = SnapshotCache::Time;

struct Fixture {
    std::atomic<int> loads{0};
    std::atomic<std::uint64_t> version{0};
    std::atomic<Time::rep> now_ticks{(Time{} + 100s).time_since_epoch().count()};
    std::function<void()> during_load = [] {};

    Time now() const { return Time(Time::duration(now_ticks.load())); }
    void advance(std::chrono::milliseconds d) {
        now_ticks += std::chrono::duration_cast<Time::duration>(d).count();
    }

    SnapshotCache cache(std::chrono::milliseconds max_age) {
        return SnapshotCache(
            {[this] {
                 domain::AllocationSnapshot s;
                 s.unfinished_ids.push_back(++loads);  // numbered in the order they start
                 during_load();
                 return s;
             },
             [this] { return version.load(); }, [this] { return now(); }},
            max_age);
    }
};

/// Holds a load until opened, so a test can make requests arrive while it is out.
struct Gate {
    std::promise<void> open;
    std::shared_future<void> opened = open.get_future().share();
    std::atomic<bool> entered{false};
    void pass() {
        entered = true;
        opened.wait();
    }
    void wait_entered() const {
        while (!entered) std::this_thread::yield();
    }
};

int which(const SnapshotCache::Loaded& l) { return static_cast<int>(l.snapshot->unfinished_ids.at(0)); }

TEST(SnapshotCache, RequestsWithinTheAgeShareOneLoad) {
    Fixture f;
    auto cache = f.cache(100ms);
    const auto first = cache.get();
    f.advance(60ms);
    const auto second = cache.get();
    EXPECT_EQ(which(first), 1);
    EXPECT_EQ(which(second), 1);
    EXPECT_EQ(second.started, first.started);  // how old it really is, for the reservations
    f.advance(50ms);                            // 110 ms after the load started
    EXPECT_EQ(which(cache.get()), 2);
    EXPECT_EQ(cache.loads(), 2u);
    EXPECT_EQ(cache.shared(), 1u);
}

TEST(SnapshotCache, AChangeCountedBeforeTheRequestIsAlwaysSeen) {
    Fixture f;
    auto cache = f.cache(10'000ms);
    EXPECT_EQ(which(cache.get()), 1);
    f.version = 1;  // e.g. a task was submitted and committed
    EXPECT_EQ(which(cache.get()), 2);
    EXPECT_EQ(which(cache.get()), 2);
}

TEST(SnapshotCache, AChangeDuringALoadMakesThatLoadTooOldForLaterRequests) {
    Fixture f;
    auto cache = f.cache(10'000ms);
    f.during_load = [&] { f.version = 7; };  // committed while the load ran: maybe not in it
    EXPECT_EQ(which(cache.get()), 1);
    f.during_load = [] {};
    EXPECT_EQ(which(cache.get()), 2);
}

TEST(SnapshotCache, NotBeforeForcesALoadStartedAfterIt) {
    Fixture f;
    auto cache = f.cache(10'000ms);
    const auto first = cache.get();
    f.advance(1ms);
    const auto lost_race_at = f.now();
    const auto second = cache.get(lost_race_at);
    EXPECT_EQ(which(second), 2);
    EXPECT_GE(second.started, lost_race_at);
    EXPECT_EQ(which(cache.get(first.started)), 2);  // the newer one also qualifies
}

TEST(SnapshotCache, ZeroAgeStillSharesALoadThatStartedAtTheSameInstant) {
    Fixture f;
    auto cache = f.cache(0ms);
    EXPECT_EQ(which(cache.get()), 1);
    f.advance(1ms);
    EXPECT_EQ(which(cache.get()), 2);
}

TEST(SnapshotCache, ConcurrentRequestsWaitForTheLoadInFlight) {
    Fixture f;
    auto cache = f.cache(100ms);
    Gate gate;
    f.during_load = [&] { gate.pass(); };
    auto first = std::async(std::launch::async, [&] { return cache.get(); });
    gate.wait_entered();
    // Arrives while the first load is out: it waits for it rather than loading again.
    auto second = std::async(std::launch::async, [&] { return cache.get(); });
    while (cache.shared() == 0) std::this_thread::yield();
    gate.open.set_value();
    EXPECT_EQ(which(first.get()), 1);
    EXPECT_EQ(which(second.get()), 1);
    EXPECT_EQ(cache.loads(), 1u);
}

TEST(SnapshotCache, ARequestThatMustSeeANewerChangeDoesNotWaitForAnOlderLoad) {
    Fixture f;
    auto cache = f.cache(100ms);
    Gate gate;
    std::atomic<int> in_load{0};
    f.during_load = [&] {
        if (++in_load == 1) gate.pass();  // only the first load blocks
    };
    auto first = std::async(std::launch::async, [&] { return cache.get(); });
    gate.wait_entered();
    f.version = 1;  // a submission committed after the first load started
    EXPECT_EQ(which(cache.get()), 2);  // loads on its own, while the first is still out
    gate.open.set_value();
    EXPECT_EQ(which(first.get()), 1);
    EXPECT_EQ(which(cache.get()), 2);  // the older load does not replace the newer one
}

TEST(SnapshotCache, AFailedLoadFailsItsWaitersAndIsNotKept) {
    Fixture f;
    auto cache = f.cache(100ms);
    Gate gate;
    f.during_load = [&] {
        gate.pass();
        throw std::runtime_error("database away");
    };
    auto first = std::async(std::launch::async, [&] { return cache.get(); });
    gate.wait_entered();
    auto second = std::async(std::launch::async, [&] { return cache.get(); });
    while (cache.shared() == 0) std::this_thread::yield();
    gate.open.set_value();
    EXPECT_THROW(first.get(), std::runtime_error);
    EXPECT_THROW(second.get(), std::runtime_error);
    f.during_load = [] {};
    EXPECT_EQ(which(cache.get()), 2);  // the next request loads again
}

}  // namespace
}  // namespace roomwise::services
