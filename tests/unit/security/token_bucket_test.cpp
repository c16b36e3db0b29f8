#include "security/token_bucket.hpp"

#include <gtest/gtest.h>

#include "security/rate_limiter.hpp"

namespace roomwise::security {
namespace {

using std::chrono::milliseconds;
const TokenBucket::Instant t0{std::chrono::seconds(1000)};

TEST(TokenBucket, BurstThenRefillAtTheRate) {
    TokenBucket b(10.0, 3.0, t0);  // 10/s, burst 3
    EXPECT_TRUE(b.try_take(t0));
    EXPECT_TRUE(b.try_take(t0));
    EXPECT_TRUE(b.try_take(t0));
    EXPECT_FALSE(b.try_take(t0));
    EXPECT_NEAR(b.wait_time(t0).count(), 0.1, 1e-9);  // one token per 100 ms
    EXPECT_FALSE(b.try_take(t0 + milliseconds(50)));
    EXPECT_NEAR(b.wait_time(t0 + milliseconds(50)).count(), 0.05, 1e-9);
    EXPECT_TRUE(b.try_take(t0 + milliseconds(100)));
    EXPECT_FALSE(b.try_take(t0 + milliseconds(100)));
    // A long pause refills to the burst, not beyond.
    const auto later = t0 + std::chrono::seconds(60);
    EXPECT_TRUE(b.full(later));
    EXPECT_TRUE(b.try_take(later));
    EXPECT_TRUE(b.try_take(later));
    EXPECT_TRUE(b.try_take(later));
    EXPECT_FALSE(b.try_take(later));
}

TEST(TokenBucket, SustainedRateIsTheConfiguredRate) {
    TokenBucket b(50.0, 100.0, t0);
    int allowed = 0;
    // 10 s of one request per millisecond: the burst, then 50 per second.
    for (int ms = 0; ms < 10'000; ++ms) allowed += b.try_take(t0 + milliseconds(ms)) ? 1 : 0;
    EXPECT_NEAR(allowed, 100 + 50 * 10, 2);
}

TEST(TokenBucket, ClockGoingBackwardsAddsNothing) {
    TokenBucket b(1.0, 1.0, t0);
    EXPECT_TRUE(b.try_take(t0));
    EXPECT_FALSE(b.try_take(t0 - std::chrono::seconds(5)));
    EXPECT_FALSE(b.try_take(t0 + milliseconds(500)));
    EXPECT_TRUE(b.try_take(t0 + milliseconds(1000)));
}

TEST(RateLimiter, ClientsHaveBucketsOfTheirOwn) {
    RateLimiter limiter({2.0, 2.0, 100});
    EXPECT_TRUE(limiter.check("alice", t0).allowed);
    EXPECT_TRUE(limiter.check("alice", t0).allowed);
    auto d = limiter.check("alice", t0);
    EXPECT_FALSE(d.allowed);
    EXPECT_NEAR(d.retry_after.count(), 0.5, 1e-9);
    EXPECT_TRUE(limiter.check("bob", t0).allowed);  // alice's flood does not touch bob
    EXPECT_TRUE(limiter.check("alice", t0 + milliseconds(500)).allowed);
    EXPECT_EQ(limiter.clients(), 2u);
}

TEST(RateLimiter, ZeroRateMeansNoLimit) {
    RateLimiter limiter({0.0, 1.0, 100});
    for (int i = 0; i < 1000; ++i) ASSERT_TRUE(limiter.check("x", t0).allowed);
    EXPECT_EQ(limiter.clients(), 0u);
}

TEST(RateLimiter, ForgetsIdleClientsAndBoundsMemory) {
    RateLimiter limiter({1.0, 1.0, 2});
    EXPECT_TRUE(limiter.check("a", t0).allowed);
    EXPECT_TRUE(limiter.check("b", t0).allowed);
    // Both busy: a third client shares the overflow bucket with later newcomers.
    EXPECT_TRUE(limiter.check("c", t0).allowed);
    EXPECT_FALSE(limiter.check("d", t0).allowed);
    EXPECT_LE(limiter.clients(), 3u);
    // Later everybody is idle again: the newcomer gets a bucket of its own.
    const auto later = t0 + std::chrono::seconds(10);
    EXPECT_TRUE(limiter.check("e", later).allowed);
    EXPECT_LE(limiter.clients(), 2u);
}

}  // namespace
}  // namespace roomwise::security
