#include "services/door_forecast.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <map>

namespace roomwise::services {
namespace {

using namespace std::chrono;
using namespace std::chrono_literals;
using domain::Timestamp;

/// Monday 2026-06-01 00:00 UTC: the fixed clock of these tests.
Timestamp monday() { return sys_days{year{2026} / June / 1}; }

/// A lookup given as a function, and an uncertainty that is the hour of day / 100, so a test
/// sees which instant each answer is for.
class FakeSource final : public DoorPredictionSource, public domain::OpenPossibilityLookup {
public:
    std::function<double(domain::DoorId, Timestamp)> p = [](domain::DoorId, Timestamp) {
        return 0.5;
    };
    mutable std::vector<Timestamp> asked;

    std::string model() const override { return "fake"; }
    const domain::OpenPossibilityLookup& lookup() const override { return *this; }
    double uncertainty(domain::DoorId, Timestamp at) const override {
        return static_cast<double>(domain::week_time_of(at).time_of_day.count()) / 3600.0 / 100.0;
    }
    std::string describe(domain::DoorId door) const override {
        return "door " + std::to_string(door);
    }
    double possibility(domain::DoorId door, Timestamp at) const override {
        asked.push_back(at);
        return p(door, at);
    }
};

domain::DoorState door(domain::DoorId id) {
    domain::DoorState d;
    d.door.id = id;
    return d;
}

/// Open (0.9) in [from, to) hours of every day, else 0.1.
std::function<double(domain::DoorId, Timestamp)> open_between(int from_h, int to_h) {
    return [=](domain::DoorId, Timestamp at) {
        const auto h = domain::week_time_of(at).time_of_day / 1h;
        return h >= from_h && h < to_h ? 0.9 : 0.1;
    };
}

TEST(WeekdayHours, EachHourAtItsNextOccurrenceByItsMiddle) {
    const Timestamp now = monday() + 9h + 12min;  // Monday 09:12
    const auto mon = weekday_hours(now, 1);
    ASSERT_EQ(mon.size(), 24u);
    EXPECT_EQ(mon[0], monday() + days(7));        // 00:00 has passed: next Monday
    EXPECT_EQ(mon[8], monday() + days(7) + 8h);   // 08:30 < 09:12: next Monday
    EXPECT_EQ(mon[9], monday() + 9h);             // 09:30 is still to come: today
    EXPECT_EQ(mon[23], monday() + 23h);
    const auto wed = weekday_hours(now, 3);
    EXPECT_EQ(wed[0], monday() + days(2));
    EXPECT_EQ(wed[17], monday() + days(2) + 17h);
    const auto sun = weekday_hours(now, 7);
    EXPECT_EQ(sun[5], monday() + days(6) + 5h);
    // Past the middle of 09:00-10:00, that hour is next week's.
    EXPECT_EQ(weekday_hours(monday() + 9h + 31min, 1)[9], monday() + days(7) + 9h);
    // On Sunday evening, Monday is tomorrow.
    EXPECT_EQ(weekday_hours(monday() - 2h, 1)[0], monday());
}

TEST(ConsecutiveHours, FromTheHourOfTheStart) {
    const auto h = consecutive_hours(monday() + 9h + 59min, 3);
    ASSERT_EQ(h.size(), 3u);
    EXPECT_EQ(h[0], monday() + 9h);
    EXPECT_EQ(h[2], monday() + 11h);
    EXPECT_TRUE(consecutive_hours(monday(), 0).empty());
}

TEST(ForecastDoors, AsksTheModelAtTheMiddleOfEachHourWithItsUncertainty) {
    FakeSource source;
    source.p = open_between(13, 15);
    const Timestamp now = monday() + 10h;
    const std::vector<domain::DoorState> doors{door(4), door(2)};
    const auto hours = consecutive_hours(now, 24);
    const auto f = forecast_doors(now, source, doors, hours, NextOpenRule{});
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0].door, 4);  // the order given
    EXPECT_EQ(f[1].door, 2);
    EXPECT_EQ(f[0].description, "door 4");
    ASSERT_EQ(f[0].hours.size(), 24u);
    const auto& h13 = f[0].hours[3];
    EXPECT_EQ(h13.start, monday() + 13h);
    EXPECT_EQ(h13.at, monday() + 13h + 30min);
    EXPECT_DOUBLE_EQ(h13.p_open, 0.9);
    EXPECT_DOUBLE_EQ(h13.uncertainty, (13.5) / 100.0);
    EXPECT_DOUBLE_EQ(f[0].hours[5].p_open, 0.1);  // 15:30
    EXPECT_EQ(f[0].hours[23].start, monday() + 33h);  // Tuesday 09:00
}

TEST(ForecastDoors, NextLikelyOpenIsTheFirstTimeTheThresholdIsReached) {
    FakeSource source;
    source.p = [](domain::DoorId d, Timestamp at) {
        if (d == 2) return 0.8;  // always likely open
        return open_between(13, 15)(d, at);
    };
    const Timestamp now = monday() + 10h + 2min;
    const std::vector<domain::DoorState> doors{door(1), door(2)};
    const auto f = forecast_doors(now, source, doors, {}, NextOpenRule{});
    ASSERT_TRUE(f[0].next_likely_open);
    EXPECT_EQ(*f[0].next_likely_open, monday() + 13h);
    ASSERT_TRUE(f[1].next_likely_open);
    EXPECT_EQ(*f[1].next_likely_open, now);  // now itself
    // A threshold nothing reaches: none.
    NextOpenRule strict;
    strict.threshold = 0.95;
    EXPECT_FALSE(forecast_doors(now, source, doors, {}, strict)[0].next_likely_open);
}

TEST(ForecastDoors, NextLikelyOpenFallsOnTheStepWhateverTheClocksNanoseconds) {
    FakeSource source;
    source.p = open_between(13, 15);
    const std::vector<domain::DoorState> doors{door(1)};
    // A simulated clock lands anywhere: 10:02:07.123456789 on some day of 2026.
    for (int day = 0; day < 40; ++day) {
        const Timestamp now = monday() + days(day) + 10h + 2min + 7s + 123456789ns;
        const auto f = forecast_doors(now, source, doors, {}, NextOpenRule{});
        ASSERT_TRUE(f[0].next_likely_open);
        EXPECT_EQ(*f[0].next_likely_open, monday() + days(day) + 13h) << "day " << day;
    }
}

TEST(ForecastDoors, NextLikelyOpenStaysWithinTheHorizon) {
    FakeSource source;
    source.p = open_between(23, 24);
    const Timestamp now = monday() + 10h;
    const std::vector<domain::DoorState> doors{door(1)};
    NextOpenRule rule;  // 12 h: up to 22:00
    EXPECT_FALSE(forecast_doors(now, source, doors, {}, rule)[0].next_likely_open);
    rule.horizon = 13h;  // up to 23:00 exactly
    const auto f = forecast_doors(now, source, doors, {}, rule);
    ASSERT_TRUE(f[0].next_likely_open);
    EXPECT_EQ(*f[0].next_likely_open, monday() + 23h);
}

TEST(ForecastDoors, ADoorJustSeenClosedIsNotLikelyOpenUntilTheHoldEnds) {
    FakeSource source;
    source.p = [](domain::DoorId, Timestamp) { return 0.8; };
    const Timestamp now = monday() + 10h;
    auto seen = door(1);
    seen.open = false;
    seen.last_update = now - 2min;  // closed at 09:58: taken as closed until 10:08
    const std::vector<domain::DoorState> doors{seen, door(2)};
    NextOpenRule ten_minutes;
    ten_minutes.observation_hold_s = 600;
    const auto f = forecast_doors(now, source, doors, consecutive_hours(now, 1), ten_minutes);
    ASSERT_TRUE(f[0].next_likely_open);
    EXPECT_EQ(*f[0].next_likely_open, monday() + 10h + 10min);  // the first 5-minute step after
    // With the default hold (300 s): closed until 10:03, likely open from the 10:05 step.
    EXPECT_EQ(*forecast_doors(now, source, doors, {}, NextOpenRule{})[0].next_likely_open,
              monday() + 10h + 5min);
    EXPECT_EQ(*f[1].next_likely_open, now);
    // The hourly prediction is the model's own: the hold changes only next_likely_open.
    EXPECT_DOUBLE_EQ(f[0].hours[0].p_open, 0.8);
    NextOpenRule no_hold;
    no_hold.observation_hold_s = 0;
    EXPECT_EQ(*forecast_doors(now, source, doors, {}, no_hold)[0].next_likely_open, now);
}

}  // namespace
}  // namespace roomwise::services
