#include "app/background_loop.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace roomwise::app {
namespace {

using namespace std::chrono_literals;

TEST(BackgroundLoop, RunsAtOnceThenEveryPeriodAndStopsWithoutWaitingOutThePeriod) {
    std::atomic<int> rounds{0};
    {
        BackgroundLoop loop(1h, [&] { ++rounds; });
        while (rounds.load() == 0) std::this_thread::sleep_for(1ms);
        const auto before = std::chrono::steady_clock::now();
        loop.stop();
        EXPECT_LT(std::chrono::steady_clock::now() - before, 30s);  // not the hour
        loop.stop();  // idempotent
    }
    EXPECT_EQ(rounds.load(), 1);

    std::atomic<int> fast{0};
    {
        BackgroundLoop loop(1ms, [&] { ++fast; });
        while (fast.load() < 3) std::this_thread::sleep_for(1ms);
    }  // the destructor stops it
    const int stopped_at = fast.load();
    std::this_thread::sleep_for(20ms);
    EXPECT_EQ(fast.load(), stopped_at);
}

}  // namespace
}  // namespace roomwise::app
