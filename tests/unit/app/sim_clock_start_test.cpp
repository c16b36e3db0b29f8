#include "app/sim_clock_start.hpp"

#include <gtest/gtest.h>

#include "absl/time/time.h"

namespace roomwise::app {
namespace {

using namespace std::chrono_literals;

domain::Timestamp utc(const char* rfc3339) {
    absl::Time t;
    std::string err;
    EXPECT_TRUE(absl::ParseTime(absl::RFC3339_full, rfc3339, &t, &err)) << err;
    return absl::ToChronoTime(t);
}

const auto kEpoch = utc("2026-12-14T08:00:00Z");
const auto kWall1 = utc("2026-12-18T10:00:00Z");

SimClockParams first_start() {
    auto s = plan_sim_clock_start(std::nullopt, kEpoch, 60.0, kWall1, false);
    EXPECT_TRUE(s.ok()) << s.status();
    return s->clock;
}

TEST(SimClockStartTest, NewClockStartsAtTheEpochOrNextMonday) {
    const auto c = first_start();
    EXPECT_EQ(c.epoch, kEpoch);
    EXPECT_EQ(c.wall_anchor, kWall1);
    EXPECT_EQ(c.requested_epoch, kEpoch);
    auto d = plan_sim_clock_start(std::nullopt, std::nullopt, 60.0, kWall1, false);  // a Friday
    ASSERT_TRUE(d.ok());
    EXPECT_EQ(d->clock.epoch, utc("2026-12-21T08:00:00Z"));
    EXPECT_FALSE(d->clock.requested_epoch);
}

// Issue 14: a restart with the very flags of the first start turned the clock back to the epoch.
TEST(SimClockStartTest, RestartWithTheSameEpochContinuesTheClock) {
    const auto stored = first_start();
    const auto wall2 = kWall1 + 73s;  // 73 wall s later: 73 simulated minutes at 60x
    auto s = plan_sim_clock_start(stored, kEpoch, 60.0, wall2, false);
    ASSERT_TRUE(s.ok()) << s.status();
    EXPECT_EQ(s->clock.epoch, stored.epoch);
    EXPECT_EQ(s->clock.wall_anchor, stored.wall_anchor);
    EXPECT_FALSE(s->turned_back);
    const auto now = kEpoch + std::chrono::duration_cast<domain::Duration>(60.0 * 73s);
    EXPECT_EQ(s->clock.epoch + std::chrono::duration_cast<domain::Duration>(
                                   60.0 * (wall2 - s->clock.wall_anchor)),
              now);
}

TEST(SimClockStartTest, RestartWithoutAnEpochOrAtANewSpeedContinues) {
    const auto stored = first_start();
    const auto wall2 = kWall1 + 10s;
    auto same = plan_sim_clock_start(stored, std::nullopt, 60.0, wall2, false);
    ASSERT_TRUE(same.ok());
    EXPECT_EQ(same->clock.epoch, kEpoch);
    auto faster = plan_sim_clock_start(stored, kEpoch, 120.0, wall2, false);
    ASSERT_TRUE(faster.ok());
    EXPECT_EQ(faster->clock.epoch, kEpoch + 600s);  // the stored clock's time at the restart
    EXPECT_EQ(faster->clock.wall_anchor, wall2);
    EXPECT_EQ(faster->clock.speed, 120.0);
    EXPECT_EQ(faster->clock.requested_epoch, kEpoch);  // so the next restart continues too
}

TEST(SimClockStartTest, ALaterEpochMovesForward) {
    const auto stored = first_start();
    const auto tuesday = utc("2026-12-15T08:00:00Z");
    auto s = plan_sim_clock_start(stored, tuesday, 60.0, kWall1 + 60s, false);
    ASSERT_TRUE(s.ok()) << s.status();
    EXPECT_EQ(s->clock.epoch, tuesday);
    EXPECT_EQ(s->clock.requested_epoch, tuesday);
    EXPECT_FALSE(s->turned_back);
}

TEST(SimClockStartTest, AnEarlierEpochNeedsTheResetFlag) {
    auto stored = first_start();
    const auto earlier = utc("2026-12-14T07:00:00Z");
    auto refused = plan_sim_clock_start(stored, earlier, 60.0, kWall1 + 60s, false);
    ASSERT_TRUE(absl::IsFailedPrecondition(refused.status())) << refused.status();
    EXPECT_NE(refused.status().message().find("--reset-sim-clock"), std::string::npos);
    EXPECT_NE(refused.status().message().find("2026-12-14T07:00:00"), std::string::npos);
    auto reset = plan_sim_clock_start(stored, earlier, 60.0, kWall1 + 60s, true);
    ASSERT_TRUE(reset.ok());
    EXPECT_TRUE(reset->turned_back);
    EXPECT_EQ(reset->clock.epoch, earlier);
    // A clock stored before migration 0004 has no requested epoch: its epoch stands for it.
    stored.requested_epoch.reset();
    auto old = plan_sim_clock_start(stored, kEpoch, 60.0, kWall1 + 60s, false);
    ASSERT_TRUE(old.ok());
    EXPECT_EQ(old->clock.wall_anchor, kWall1);
}

}  // namespace
}  // namespace roomwise::app
