#include "allocator/open_possibility_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "domain/open_possibility_learning.hpp"
#include "fakes.hpp"

namespace roomwise::allocator {
namespace {

using namespace testing;

TEST(LearnedPossibility, BetaPriorWithPseudoCount) {
    EXPECT_DOUBLE_EQ(domain::learned_possibility(0.5, 0, 0, 4.0), 0.5);
    EXPECT_DOUBLE_EQ(domain::learned_possibility(0.8, 3, 4, 4.0), (3.2 + 3.0) / 8.0);
    EXPECT_DOUBLE_EQ(domain::learned_possibility(0.8, 0, 4, 4.0), 0.4);
    EXPECT_DOUBLE_EQ(domain::learned_possibility(0.2, 0, 0, 0.0 + 1.0), 0.2);
    // Many measurements approach the observed ratio.
    EXPECT_NEAR(domain::learned_possibility(0.9, 1000, 10000, 4.0), 0.1, 1e-3);
}

TEST(OpenPossibilityTable, RecordUpdatesOnlyItsSlot) {
    OpenPossibilityTable table;
    table.set_prior(1, 0.8);
    const auto t = monday_10am() + 15min;  // Monday slot 10:00-11:00
    EXPECT_DOUBLE_EQ(table.possibility(1, t), 0.8);
    table.record(1, t, false);
    table.record(1, t + 30min, false);
    table.record(1, t + 40min, true);  // 10:55, same slot
    EXPECT_DOUBLE_EQ(table.possibility(1, t), domain::learned_possibility(0.8, 1, 3, 4.0));
    EXPECT_DOUBLE_EQ(table.possibility(1, t + 1h), 0.8);   // 11:15 untouched
    EXPECT_DOUBLE_EQ(table.possibility(1, t + 24h), 0.8);  // Tuesday untouched
    EXPECT_DOUBLE_EQ(table.possibility(1, t + 7 * 24h),    // next Monday: same slot
                     domain::learned_possibility(0.8, 1, 3, 4.0));
    const auto row = table.row(1, t);
    ASSERT_TRUE(row);
    EXPECT_EQ(row->iso_weekday, 1);
    EXPECT_EQ(row->slot_start, 10h);
    EXPECT_EQ(row->slot_end, 11h);
    EXPECT_EQ(row->opened, 1);
    EXPECT_EQ(row->total, 3);
}

TEST(LearnedPossibility, PosteriorSdIsTheBetaPosteriorsStandardDeviation) {
    // Beta(a, b): var = a b / ((a + b)^2 (a + b + 1)). k = 4, init 0.5, no data: Beta(2, 2).
    EXPECT_DOUBLE_EQ(domain::learned_possibility_sd(0.5, 0, 0, 4.0), std::sqrt(4.0 / (16.0 * 5.0)));
    // k = 4, init 0.8, 3 of 4 open: Beta(6.2, 1.8).
    const double a = 6.2, b = 1.8;
    EXPECT_NEAR(domain::learned_possibility_sd(0.8, 3, 4, 4.0),
                std::sqrt(a * b / ((a + b) * (a + b) * (a + b + 1.0))), 1e-12);
    // Evidence shrinks it like 1/sqrt(n); an overwhelming prior (the oracle's) leaves nothing.
    EXPECT_LT(domain::learned_possibility_sd(0.5, 50, 100, 4.0),
              domain::learned_possibility_sd(0.5, 5, 10, 4.0) / 2.5);
    EXPECT_LT(domain::learned_possibility_sd(0.3, 0, 0, 1e12), 1e-6);
}

TEST(OpenPossibilityTable, UncertaintyFollowsItsSlotsCounts) {
    OpenPossibilityTable table;
    table.set_prior(1, 0.5);
    const auto t = monday_10am() + 15min;
    const double unmeasured = table.uncertainty(1, t);
    EXPECT_DOUBLE_EQ(unmeasured, domain::learned_possibility_sd(0.5, 0, 0, 4.0));
    for (int i = 0; i < 12; ++i) table.record(1, t + std::chrono::minutes(i), i % 3 == 0);
    EXPECT_DOUBLE_EQ(table.uncertainty(1, t), domain::learned_possibility_sd(0.5, 4, 12, 4.0));
    EXPECT_LT(table.uncertainty(1, t), unmeasured);
    EXPECT_DOUBLE_EQ(table.uncertainty(1, t + 1h), unmeasured);  // 11:15 untouched
    // A door the table does not know: its unknown_door_possibility prior, unmeasured.
    EXPECT_DOUBLE_EQ(table.uncertainty(77, t), domain::learned_possibility_sd(0.5, 0, 0, 4.0));
}

TEST(OpenPossibilityTable, UnknownDoorAndConfigurableSlots) {
    OpenPossibilityTable table(OpenPossibilityTableConfig{30min, 2.0, 0.3});
    EXPECT_EQ(table.slots_per_day(), 48);
    EXPECT_DOUBLE_EQ(table.possibility(42, monday_10am()), 0.3);
    EXPECT_FALSE(table.row(42, monday_10am()));
    table.record(42, monday_10am(), true);  // 10:00-10:30
    EXPECT_DOUBLE_EQ(table.possibility(42, monday_10am() + 29min), (0.6 + 1.0) / 3.0);
    EXPECT_DOUBLE_EQ(table.possibility(42, monday_10am() + 31min), 0.3);
}

TEST(OpenPossibilityTable, LoadsRowsAndRejectsBadOnes) {
    OpenPossibilityTable table;
    table.set_priors(test_building());
    domain::OpenPossibility row{2, 1, 10h, 11h, 0.8, 0.123 /* ignored */, 6, 8};
    ASSERT_TRUE(table.load(row).ok());
    EXPECT_DOUBLE_EQ(table.possibility(2, monday_10am()), (0.8 * 4 + 6) / 12.0);
    EXPECT_DOUBLE_EQ(table.possibility(3, monday_10am()), 0.5);  // building prior

    auto bad = row;
    bad.iso_weekday = 8;
    EXPECT_FALSE(table.load(bad).ok());
    bad = row;
    bad.slot_start = 10h + 5min;
    const auto s = table.load(bad);
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find("36300"), std::string_view::npos) << s.message();
    bad = row;
    bad.opened = 9;
    EXPECT_FALSE(table.load(bad).ok());
}

TEST(OpenPossibilityTable, ValidatesConfig) {
    EXPECT_TRUE(OpenPossibilityTable::validate({}).ok());
    EXPECT_FALSE(OpenPossibilityTable::validate({7min, 4.0, 0.5}).ok());
    EXPECT_FALSE(OpenPossibilityTable::validate({0min, 4.0, 0.5}).ok());
    EXPECT_FALSE(OpenPossibilityTable::validate({60min, -1.0, 0.5}).ok());
    EXPECT_THROW(OpenPossibilityTable(OpenPossibilityTableConfig{7min}), std::invalid_argument);
}

}  // namespace
}  // namespace roomwise::allocator
