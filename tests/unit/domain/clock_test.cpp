#include "domain/clock.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stop_token>
#include <thread>

namespace roomwise::domain {
namespace {

using namespace std::chrono_literals;

Timestamp t0() { return Timestamp{} + std::chrono::hours(24 * 20000); }

void wait_for_sleepers(const ManualClock& clock, int n) {
    while (clock.sleepers() < n) std::this_thread::sleep_for(1ms);
}

TEST(ManualClock, AdvanceWakesASleeperAtItsDeadlineAndNotBefore) {
    ManualClock clock(t0());
    std::atomic<bool> woke{false};
    std::atomic<bool> reached{false};
    std::thread sleeper([&] {
        reached = clock.sleep_until(t0() + 10s, std::stop_token{});
        woke = true;
    });
    wait_for_sleepers(clock, 1);
    clock.advance(9s);
    std::this_thread::sleep_for(50ms);  // it had the time to wake, had it been woken
    EXPECT_FALSE(woke.load());
    EXPECT_EQ(clock.sleepers(), 1);
    clock.advance(1s);
    sleeper.join();
    EXPECT_TRUE(woke.load());
    EXPECT_TRUE(reached.load());
    EXPECT_EQ(clock.sleepers(), 0);
    EXPECT_EQ(clock.now(), t0() + 10s);
}

TEST(ManualClock, SetWakesEverySleeperWhoseDeadlineItPasses) {
    ManualClock clock(t0());
    std::atomic<int> woke{0};
    std::thread a([&] { clock.sleep_until(t0() + 5s); ++woke; });
    std::thread b([&] { clock.sleep_until(t0() + 1h); ++woke; });
    wait_for_sleepers(clock, 2);
    clock.set(t0() + 6s);
    a.join();
    std::this_thread::sleep_for(50ms);
    EXPECT_EQ(woke.load(), 1);
    clock.set(t0() + 2h);
    b.join();
    EXPECT_EQ(woke.load(), 2);
}

TEST(ManualClock, APassedDeadlineReturnsAtOnce) {
    ManualClock clock(t0());
    EXPECT_TRUE(clock.sleep_until(t0(), std::stop_token{}));
    EXPECT_TRUE(clock.sleep_until(t0() - 1s, std::stop_token{}));
}

TEST(ManualClock, AStopInterruptsTheSleep) {
    ManualClock clock(t0());
    std::stop_source stop;
    std::atomic<bool> reached{true};
    std::thread sleeper([&] { reached = clock.sleep_until(t0() + 1h, stop.get_token()); });
    wait_for_sleepers(clock, 1);
    stop.request_stop();
    sleeper.join();
    EXPECT_FALSE(reached.load());
    EXPECT_EQ(clock.now(), t0());
    // Already stopped: returns at once, false.
    EXPECT_FALSE(clock.sleep_until(t0() + 1h, stop.get_token()));
}

TEST(ManualClock, ReportsTheSpeedItWasGivenAndScalesWallPolicies) {
    ManualClock clock(t0(), 60.0);
    EXPECT_DOUBLE_EQ(clock.speed(), 60.0);
    EXPECT_DOUBLE_EQ(clock.simulated_of_wall(Seconds(30)).count(), 1800.0);
}

TEST(SystemClock, SleepsUntilAWallDeadlineAndAStopEndsItEarly) {
    SystemClock clock;
    const auto deadline = clock.now() + 20ms;
    EXPECT_TRUE(clock.sleep_until(deadline, std::stop_token{}));
    EXPECT_GE(clock.now(), deadline);

    std::stop_source stop;
    const auto started = steady_now();
    std::thread stopper([&] {
        std::this_thread::sleep_for(20ms);
        stop.request_stop();
    });
    EXPECT_FALSE(clock.sleep_until(clock.now() + 1h, stop.get_token()));
    stopper.join();
    EXPECT_LT(steady_now() - started, 30s);  // not the hour
}

TEST(ScaledClock, DerivesSimulatedTimeFromEpochSpeedAndAnchor) {
    const auto wall = wall_now();
    ScaledClock clock(t0(), 10.0, wall);
    EXPECT_EQ(clock.at(wall), t0());
    EXPECT_EQ(clock.at(wall + 3s), t0() + 30s);
    EXPECT_DOUBLE_EQ(clock.speed(), 10.0);
    EXPECT_EQ(clock.epoch(), t0());
    EXPECT_EQ(clock.wall_anchor(), wall);
}

TEST(ScaledClock, ResetReanchorsTheTimeLineAndTheSpeed) {
    const auto wall = wall_now();
    ScaledClock clock(t0(), 10.0, wall);
    clock.reset(t0() + 1h, 2.0, wall + 5s);
    EXPECT_EQ(clock.at(wall + 5s), t0() + 1h);
    EXPECT_EQ(clock.at(wall + 8s), t0() + 1h + 6s);
    EXPECT_DOUBLE_EQ(clock.speed(), 2.0);
    EXPECT_EQ(clock.epoch(), t0() + 1h);
    EXPECT_EQ(clock.wall_anchor(), wall + 5s);
    // The default clock is real time until reset.
    ScaledClock real;
    EXPECT_DOUBLE_EQ(real.speed(), 1.0);
    EXPECT_LT(std::chrono::abs(real.now() - wall_now()), 5s);
}

TEST(ScaledClock, SleepsInSimulatedTime) {
    // 1000x: ten simulated seconds are ten wall milliseconds.
    ScaledClock clock(t0(), 1000.0);
    const auto started = steady_now();
    EXPECT_TRUE(clock.sleep_until(t0() + 10s, std::stop_token{}));
    EXPECT_GE(clock.now(), t0() + 10s);
    EXPECT_LT(steady_now() - started, 5s);
}

TEST(ScaledClock, AResetWakesASleeperOntoTheNewTimeLine) {
    // A sleeper an hour of real time away; the re-anchored clock is past its deadline. It
    // wakes on the reset, well before it would re-read the clock by itself (every 2 s).
    ScaledClock clock(t0(), 1.0);
    std::atomic<bool> reached{false};
    std::thread sleeper([&] { reached = clock.sleep_until(t0() + 1h, std::stop_token{}); });
    std::this_thread::sleep_for(20ms);
    const auto reset_at = steady_now();
    clock.reset(t0() + 2h, 1.0, wall_now());
    sleeper.join();
    EXPECT_TRUE(reached.load());
    EXPECT_LT(steady_now() - reset_at, 1s);
}

TEST(ScaledClock, AStopInterruptsTheSleep) {
    ScaledClock clock(t0(), 1.0);
    std::stop_source stop;
    std::thread stopper([&] {
        std::this_thread::sleep_for(20ms);
        stop.request_stop();
    });
    const auto started = steady_now();
    EXPECT_FALSE(clock.sleep_until(t0() + 1h, stop.get_token()));
    stopper.join();
    EXPECT_LT(steady_now() - started, 30s);
}

}  // namespace
}  // namespace roomwise::domain
