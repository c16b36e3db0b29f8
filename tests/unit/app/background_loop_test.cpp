#include "app/background_loop.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "domain/clock.hpp"

namespace roomwise::app {
namespace {

using namespace std::chrono_literals;

domain::Timestamp t0() { return domain::Timestamp{} + std::chrono::hours(24 * 20000); }

template <class Pred>
void await(Pred pred) {
    while (!pred()) std::this_thread::sleep_for(1ms);
}

TEST(BackgroundLoop, RunsAtOnceThenAPeriodOfItsClockLater) {
    domain::ManualClock clock(t0());
    std::atomic<int> rounds{0};
    BackgroundLoop loop(clock, 1s, [&] { ++rounds; });
    await([&] { return rounds.load() == 1 && clock.sleepers() == 1; });
    clock.advance(999ms);
    std::this_thread::sleep_for(50ms);  // time enough for a round, had it been woken
    EXPECT_EQ(rounds.load(), 1);
    clock.advance(1ms);
    await([&] { return rounds.load() == 2 && clock.sleepers() == 1; });
    clock.advance(5s);  // one wait, one round: the loop does not catch up missed periods
    await([&] { return rounds.load() == 3 && clock.sleepers() == 1; });
    EXPECT_EQ(rounds.load(), 3);
}

TEST(BackgroundLoop, StopsWithoutWaitingOutThePeriod) {
    std::atomic<int> rounds{0};
    {
        domain::SystemClock wall;
        BackgroundLoop loop(wall, 1h, [&] { ++rounds; });
        await([&] { return rounds.load() > 0; });
        const auto before = std::chrono::steady_clock::now();
        loop.stop();
        EXPECT_LT(std::chrono::steady_clock::now() - before, 30s);  // not the hour
        loop.stop();  // idempotent
    }
    EXPECT_EQ(rounds.load(), 1);

    std::atomic<int> fast{0};
    {
        domain::ManualClock clock(t0());
        BackgroundLoop loop(clock, 1s, [&] { ++fast; });
        await([&] { return clock.sleepers() == 1; });
    }  // the destructor stops it, although the manual clock never moves
    EXPECT_EQ(fast.load(), 1);
}

}  // namespace
}  // namespace roomwise::app
