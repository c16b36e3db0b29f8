#include "common/proto_convert.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "domain/clock.hpp"

namespace roomwise::common {
namespace {

using namespace std::chrono_literals;

domain::Timestamp t0() { return domain::Timestamp{} + std::chrono::hours(24 * 20000); }

TEST(ApplyClockInfo, ReanchorsTheCoresScaledClock) {
    const auto wall = domain::wall_now();
    roomwise::v1::ClockInfo info;
    *info.mutable_epoch() = to_proto(t0());
    *info.mutable_wall_anchor() = to_proto(wall);
    info.set_speed(60.0);
    domain::ScaledClock clock;  // real time until the ClockInfo arrives
    apply_clock_info(info, clock);
    EXPECT_DOUBLE_EQ(clock.speed(), 60.0);
    EXPECT_EQ(clock.at(wall), t0());
    EXPECT_EQ(clock.at(wall + 1s), t0() + 60s);
}

TEST(ApplyClockInfo, ANonPositiveSpeedIsRealTimeAndAMissingEpochIsNow) {
    roomwise::v1::ClockInfo info;
    info.set_speed(0.0);
    domain::ScaledClock clock(t0(), 10.0);
    apply_clock_info(info, clock);
    EXPECT_DOUBLE_EQ(clock.speed(), 1.0);
    EXPECT_LT(std::chrono::abs(clock.now() - domain::wall_now()), 5s);
}

}  // namespace
}  // namespace roomwise::common
