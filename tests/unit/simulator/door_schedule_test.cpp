#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "simulator/door_schedule.hpp"
#include "simulator/door_simulator.hpp"
#include "domain/time.hpp"

namespace roomwise::sim {
namespace {

using domain::Seconds;
using domain::Timestamp;

// Monday 2020-06-01 00:00 UTC.
const Timestamp kMonday = std::chrono::sys_days{std::chrono::year{2020} / 6 / 1};

Timestamp at(int day_offset, int hour) {
    return kMonday + std::chrono::days{day_offset} + std::chrono::hours{hour};
}

std::string office_schedule_text() {
    std::ifstream in(ROOMWISE_OFFICE_SCHEDULE);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(DoorSchedule, ParsesTheShippedOfficeSchedule) {
    auto s = DoorSchedule::parse(office_schedule_text());
    ASSERT_TRUE(s.ok()) << s.status().message();
    EXPECT_DOUBLE_EQ(s->open_probability(1, "office", at(0, 10)), 0.85);
    EXPECT_DOUBLE_EQ(s->open_probability(1, "office", at(0, 12)), 0.5);
    EXPECT_DOUBLE_EQ(s->open_probability(1, "office", at(0, 22)), 0.05);
    EXPECT_DOUBLE_EQ(s->open_probability(1, "office", at(5, 10)), 0.1) << "Saturday";
    EXPECT_DOUBLE_EQ(s->open_probability(3, "meeting", at(1, 10)), 0.9);
    EXPECT_DOUBLE_EQ(s->open_probability(3, "meeting", at(1, 12)), 0.2);
    EXPECT_DOUBLE_EQ(s->open_probability(5, "kitchen", at(2, 12)), 0.95);
    EXPECT_DOUBLE_EQ(s->open_probability(7, "storage", at(2, 12)), 0.1);
    // Per-door override and the default profile for an unknown kind.
    EXPECT_DOUBLE_EQ(s->open_probability(14, "meeting", at(0, 9)), 0.95);
    EXPECT_DOUBLE_EQ(s->open_probability(14, "meeting", at(1, 9)), 0.2);
    EXPECT_DOUBLE_EQ(s->open_probability(99, "laboratory", at(0, 10)), 0.5);
    EXPECT_DOUBLE_EQ(s->open_probability(99, "laboratory", at(0, 3)), 0.1);
    EXPECT_DOUBLE_EQ(s->dwell_min().count(), 180.0);
}

TEST(DoorSchedule, ErrorsNameTheBadEntry) {
    auto bad_p = DoorSchedule::parse(R"(
profiles:
  default: {base: 0.1, rules: [{days: weekdays, hours: [9, 12], p: 1.5}]}
)");
    ASSERT_FALSE(bad_p.ok());
    EXPECT_NE(bad_p.status().message().find("1.5"), absl::string_view::npos) << bad_p.status().message();

    auto bad_hours = DoorSchedule::parse("profiles: {default: {rules: [{hours: [12, 9], p: 0.5}]}}");
    ASSERT_FALSE(bad_hours.ok());
    EXPECT_NE(bad_hours.status().message().find("[12, 9]"), absl::string_view::npos);

    auto no_default = DoorSchedule::parse("profiles: {office: {base: 0.5}}");
    ASSERT_FALSE(no_default.ok());
    EXPECT_NE(no_default.status().message().find("default"), absl::string_view::npos);

    auto unknown_profile = DoorSchedule::parse("profiles: {default: {base: 0.5}}\ndoors: [{door: 2, profile: gym}]");
    ASSERT_FALSE(unknown_profile.ok());
    EXPECT_NE(unknown_profile.status().message().find("gym"), absl::string_view::npos);

    EXPECT_FALSE(DoorSchedule::parse("profiles: [unclosed").ok());
}

TEST(DoorSimulator, OpenFrequencyMatchesTheProbability) {
    auto s = DoorSchedule::parse(R"(
dwell_minutes: [1, 5]
profiles:
  default: {base: 0.3}
  busy: {base: 0.8}
)");
    ASSERT_TRUE(s.ok()) << s.status().message();
    DoorSimulator sim(*s, {{1, {0, 0}, 1, "other"}, {2, {1, 0}, 2, "busy"}}, 42);
    int open1 = 0;
    int open2 = 0;
    int samples = 0;
    Timestamp t = kMonday;
    int changes = 0;
    bool last1 = false;
    for (int i = 0; i < 200000; ++i) {  // 200000 x 30 s = 69 days
        sim.advance(t);
        const auto st = sim.states();
        open1 += st[0].open ? 1 : 0;
        open2 += st[1].open ? 1 : 0;
        if (i > 0 && st[0].open != last1) ++changes;
        last1 = st[0].open;
        ++samples;
        t = domain::add(t, Seconds{30});
    }
    EXPECT_NEAR(static_cast<double>(open1) / samples, 0.3, 0.02);
    EXPECT_NEAR(static_cast<double>(open2) / samples, 0.8, 0.02);
    // A door keeps its state for minutes (mean dwell 3 min): no flickering every sample.
    EXPECT_LT(changes, samples / 5);
}

TEST(DoorSimulator, SameSeedSameDoors) {
    auto s = DoorSchedule::parse("profiles: {default: {base: 0.5}}");
    ASSERT_TRUE(s.ok());
    DoorSimulator a(*s, {{1, {0, 0}, 1, ""}, {2, {0, 0}, 2, ""}}, 7);
    DoorSimulator b(*s, {{1, {0, 0}, 1, ""}, {2, {0, 0}, 2, ""}}, 7);
    for (int i = 0; i < 500; ++i) {
        const auto t = domain::add(kMonday, Seconds{60.0 * i});
        a.advance(t);
        b.advance(t);
        ASSERT_EQ(a.states()[0].open, b.states()[0].open);
        ASSERT_EQ(a.states()[1].open, b.states()[1].open);
    }
}

}  // namespace
}  // namespace roomwise::sim
