#include "domain/week_slot.hpp"

#include <gtest/gtest.h>

namespace roomwise::domain {
namespace {

using namespace std::chrono;
using std::chrono::minutes;

/// 2020-06-01 (a Monday) at `h`:`m` UTC plus `us` microseconds; `day` days later.
Timestamp monday(int day, int h, int m, long us = 0) {
    return time_point_cast<Duration>(sys_days{year{2020} / June / 1} + days{day} + hours{h} +
                                     minutes{m} + microseconds{us});
}

TEST(WeekSlot, MidnightStartsTheNextWeekdaysFirstSlot) {
    const auto before = week_slot_of(monday(0, 0, 0, -1), minutes(60));  // Sunday 23:59:59.999999
    EXPECT_EQ(before.iso_weekday, 7);
    EXPECT_EQ(before.slot, 23);
    EXPECT_EQ(before.start, hours(23));
    const auto at_midnight = week_slot_of(monday(0, 0, 0), minutes(60));
    EXPECT_EQ(at_midnight.iso_weekday, 1);
    EXPECT_EQ(at_midnight.slot, 0);
    EXPECT_EQ(at_midnight.start, seconds(0));
    // Sunday -> Monday and Monday -> Tuesday alike.
    EXPECT_EQ(week_slot_of(monday(1, 0, 0), minutes(60)).iso_weekday, 2);
    EXPECT_EQ(week_slot_of(monday(1, 0, 0, -1), minutes(60)), (WeekSlot{1, 23, hours(23)}));
}

TEST(WeekSlot, ASlotIncludesItsStartAndExcludesItsEnd) {
    EXPECT_EQ(week_slot_of(monday(0, 9, 0), minutes(60)), (WeekSlot{1, 9, hours(9)}));
    EXPECT_EQ(week_slot_of(monday(0, 9, 59, 59'999'999), minutes(60)), (WeekSlot{1, 9, hours(9)}));
    EXPECT_EQ(week_slot_of(monday(0, 10, 0), minutes(60)), (WeekSlot{1, 10, hours(10)}));
    // Other slot lengths that divide a day.
    EXPECT_EQ(week_slot_of(monday(2, 9, 29, 999'999), minutes(30)), (WeekSlot{3, 18, hours(9)}));
    EXPECT_EQ(week_slot_of(monday(2, 9, 30), minutes(30)), (WeekSlot{3, 19, minutes(570)}));
    EXPECT_EQ(week_slot_of(monday(6, 23, 59), minutes(1440)), (WeekSlot{7, 0, seconds(0)}));
    EXPECT_EQ(week_slot_of(monday(6, 23, 59), minutes(1)), (WeekSlot{7, 1439, minutes(1439)}));
}

TEST(WeekSlot, TimesBeforeTheEpochAndWeeksApartShareTheirSlot) {
    // 1969-12-31 was a Wednesday; a time and the same time weeks earlier are one slot.
    const auto before_epoch =
        week_slot_of(sys_days{year{1969} / December / 31} + hours{23} + minutes{30}, minutes(60));
    EXPECT_EQ(before_epoch, (WeekSlot{3, 23, hours(23)}));
    const auto t = monday(4, 17, 45, 123);
    EXPECT_EQ(week_slot_of(t - days{7 * 52}, minutes(15)), week_slot_of(t, minutes(15)));
}

TEST(WeekSlot, WeekIndexCountsFromMondaysFirstSlot) {
    EXPECT_EQ(week_index(WeekSlot{1, 0, seconds(0)}, 24), 0);
    EXPECT_EQ(week_index(WeekSlot{1, 23, hours(23)}, 24), 23);
    EXPECT_EQ(week_index(WeekSlot{2, 0, seconds(0)}, 24), 24);
    EXPECT_EQ(week_index(WeekSlot{7, 47, minutes(1410)}, 48), 6 * 48 + 47);
}

}  // namespace
}  // namespace roomwise::domain
