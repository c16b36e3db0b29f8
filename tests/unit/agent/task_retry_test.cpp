#include "robot_agent/task_retry.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace roomwise::agent {
namespace {

using namespace std::chrono_literals;

domain::Timestamp t0() { return domain::Timestamp{} + std::chrono::hours(24 * 20000); }

TEST(TaskRetryAt, TheRetryIsKeptInServerTimeAtAnySpeed) {
    domain::ManualClock real(t0(), 1.0);
    domain::ManualClock fast(t0(), 60.0);
    EXPECT_EQ(task_retry_at(real, 30.0), t0() + 30s);
    // At 60x, 30 server seconds are half a wall second: still 30 s on the server's clock.
    EXPECT_EQ(task_retry_at(fast, 30.0), t0() + 30s);
}

TEST(TaskRetryAt, WallBoundsScaleWithTheSpeed) {
    domain::ManualClock fast(t0(), 10.0);
    // At least 200 wall ms (2 server s at 10x), at most an hour of wall time.
    EXPECT_EQ(task_retry_at(fast, 0.0), t0() + 2s);
    EXPECT_EQ(task_retry_at(fast, -5.0), t0() + 2s);
    EXPECT_EQ(task_retry_at(fast, 1e9), t0() + 10h);
    domain::ManualClock real(t0(), 1.0);
    EXPECT_EQ(task_retry_at(real, 0.05), t0() + 200ms);
}

}  // namespace
}  // namespace roomwise::agent
