// The parts of roomwise-predict-eval: reading traces, sampling them, the truth profile.
#include <gtest/gtest.h>

#include "predict_eval/door_trace.hpp"
#include "predict_eval/evaluation.hpp"
#include "predict_eval/trace_sampling.hpp"
#include "predict_eval/truth_profile.hpp"
#include "synthetic_traces.hpp"

namespace roomwise::tools {
namespace {

using namespace prediction::testing;

TEST(DoorTrace, ParsesBothFormats) {
    auto a = parse_trace("59 0\n119 1\n\n# note\n179 1\n", "a.txt", 7, 100);
    ASSERT_TRUE(a.ok()) << a.status();
    ASSERT_EQ(a->size(), 1u);
    EXPECT_EQ((*a)[0].door, 7);
    ASSERT_EQ((*a)[0].rows.size(), 3u);
    EXPECT_EQ((*a)[0].rows[1].at, domain::Timestamp{} + seconds(219));
    EXPECT_EQ((*a)[0].state_at(domain::Timestamp{} + seconds(218)), false);
    EXPECT_EQ((*a)[0].state_at(domain::Timestamp{} + seconds(219)), true);
    EXPECT_EQ((*a)[0].state_at(domain::Timestamp{} + seconds(100)), std::nullopt);

    auto b = parse_trace("door_id,timestamp,open\n2,200,1\n1,100,0\n2,100,0\n", "b.csv", 0, 0);
    ASSERT_TRUE(b.ok()) << b.status();
    ASSERT_EQ(b->size(), 2u);
    EXPECT_EQ((*b)[1].door, 2);
    EXPECT_EQ((*b)[1].rows.front().at, domain::Timestamp{} + seconds(100));  // sorted
}

TEST(DoorTrace, ErrorsNameFileLineAndText) {
    auto bad = parse_trace("59 0\n119 2\n", "tom.txt", 1, 0);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.status().message().find("tom.txt:2"), std::string::npos) << bad.status();
    EXPECT_NE(bad.status().message().find("119 2"), std::string::npos);
    EXPECT_FALSE(parse_trace("1,2\n", "x.csv", 1, 0).ok());
    EXPECT_FALSE(parse_trace("", "empty.txt", 1, 0).ok());
}

DoorTrace minute_trace(int days_long) {
    DoorTrace t;
    t.door = 1;
    for (auto m = at(0, 0); m < at(days_long, 0); m += minutes(1)) {
        t.rows.push_back({m + seconds(59), open_10_to_12_on_weekdays(m)});
    }
    return t;
}

TEST(TraceSampling, DenseTakesEveryNthMinute) {
    const auto trace = minute_trace(2);
    SamplingConfig c;
    c.every = minutes(10);
    const auto s = sample_trace(trace, at(0, 0), at(1, 0), c, 1);
    ASSERT_EQ(s.size(), 144u);
    EXPECT_EQ(s[0].at, at(0, 0) + seconds(59));
    EXPECT_EQ(s[61].open, true);  // 10:10
}

TEST(TraceSampling, RobotPassesOnlyOnWeekdaysDuringWorkingHours) {
    const auto trace = minute_trace(14);
    SamplingConfig c;
    c.kind = SamplingConfig::Kind::kRobot;
    c.seed = 5;
    const auto s = sample_trace(trace, at(0, 0), at(14, 0), c, 1);
    ASSERT_GT(s.size(), 100u);
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto wt = domain::week_time_of(s[i].at);
        EXPECT_LE(wt.iso_weekday, 5);
        EXPECT_GE(wt.time_of_day, hours(8));
        EXPECT_LT(wt.time_of_day, hours(18));
        if (i > 0 && floor<days>(s[i].at) == floor<days>(s[i - 1].at)) {
            EXPECT_GE(s[i].at - s[i - 1].at, minutes(15));
            EXPECT_LE(s[i].at - s[i - 1].at, minutes(45));
        }
    }
    const auto again = sample_trace(trace, at(0, 0), at(14, 0), c, 1);
    ASSERT_EQ(again.size(), s.size());
    EXPECT_EQ(again.back().at, s.back().at);  // seeded
}

TEST(TruthProfile, ParsesAndSimulatesLikeTheSimulator) {
    std::string csv = "door_id,room_id,room_kind,weekday,hour,open_probability\n";
    for (int wd = 1; wd <= 7; ++wd) {
        for (int h = 0; h < 24; ++h) {
            csv += "3,1,office," + std::to_string(wd) + "," + std::to_string(h) + "," +
                   (wd <= 5 && h >= 9 && h < 17 ? "0.9" : "0.05") + "\n";
        }
    }
    auto truth = TruthProfile::parse(csv, "truth.csv");
    ASSERT_TRUE(truth.ok()) << truth.status();
    ASSERT_EQ(truth->doors.size(), 1u);
    EXPECT_EQ(truth->doors[0].room_kind, "office");
    const auto traces = truth->simulate(monday(), 14, 180, 720, 1);
    ASSERT_EQ(traces.size(), 1u);
    EXPECT_EQ(traces[0].rows.size(), 14u * 1440u);
    EXPECT_EQ(traces[0].group, "office");

    EvalOptions o;
    o.train_days = 5;  // Monday to Friday of the fleet's own (robot-like) measurements
    o.test_days = 7;
    o.sampling.kind = SamplingConfig::Kind::kRobot;
    o.models = {"auto", "slot"};
    auto r = evaluate(traces, o, &*truth);
    ASSERT_TRUE(r.ok()) << r.status();
    ASSERT_TRUE(r->prior_mae_working.has_value());
    ASSERT_TRUE(r->models[0].mae_working.has_value());
    EXPECT_LT(*r->models[0].mae_working, 0.08);
    EXPECT_LT(*r->models[0].mae_working, *r->prior_mae_working);
    EXPECT_LT(*r->models[0].mae_working, *r->models[1].mae_working);

    EXPECT_FALSE(TruthProfile::parse("3,1,office,8,1,0.5\n", "t.csv").ok());
}

}  // namespace
}  // namespace roomwise::tools
