// Each model on synthetic traces with a known answer.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "prediction/auto_model.hpp"
#include "prediction/periodic_model.hpp"
#include "prediction/persistence_model.hpp"
#include "prediction/pooled_model.hpp"
#include "prediction/predictor_factory.hpp"
#include "prediction/slot_model.hpp"
#include "synthetic_traces.hpp"

namespace roomwise::prediction {
namespace {

using namespace testing;

TEST(SlotModel, IsTheThesisTable) {
    SlotModel m({});
    // (k * init + opened) / (k + total) with k = 4, init 0.5: 3 of 4 open -> 5/8.
    for (int i = 0; i < 4; ++i) m.observe(1, at(0, 10, 5 * i), i != 0);
    EXPECT_DOUBLE_EQ(m.p_open(1, at(0, 10, 30)), 5.0 / 8.0);
    EXPECT_DOUBLE_EQ(m.p_open(1, at(7, 10, 59)), 5.0 / 8.0);  // the same slot a week later
    EXPECT_DOUBLE_EQ(m.p_open(1, at(1, 10, 30)), 0.5);        // Tuesday: nothing carries over
    EXPECT_DOUBLE_EQ(m.p_open(2, at(0, 10, 30)), 0.5);        // unknown door
}

TEST(SlotModel, LearnsOnlyTheWeekdaysItSaw) {
    SlotModel m({});
    feed(m, 1, at(0, 0), at(3, 0), minutes(10), open_10_to_12_on_weekdays);  // Mon-Wed
    EXPECT_DOUBLE_EQ(m.p_open(1, at(7, 11)), 0.8);  // next Monday 11:00: (2 + 6) / (4 + 6)
    EXPECT_DOUBLE_EQ(m.p_open(1, at(3, 11)), 0.5);  // Thursday: never measured
}

TEST(PooledModel, LearnsTheWeekdayProfileFromAFewDays) {
    PooledModel m({});
    feed(m, 1, at(0, 0), at(3, 0), minutes(10), open_10_to_12_on_weekdays);  // Mon-Wed
    for (int day : {3, 4, 7}) {  // Thursday and Friday were never measured
        EXPECT_GT(m.p_open(1, at(day, 10, 30)), 0.85) << day;
        EXPECT_GT(m.p_open(1, at(day, 11, 30)), 0.85) << day;
        EXPECT_LT(m.p_open(1, at(day, 9, 30)), 0.15) << day;
        EXPECT_LT(m.p_open(1, at(day, 13, 30)), 0.15) << day;
        EXPECT_LT(m.p_open(1, at(day, 22, 0)), 0.15) << day;
    }
    // The weekend is another class: nothing measured there yet.
    EXPECT_NEAR(m.p_open(1, at(5, 11)), 0.5, 1e-9);
}

TEST(PooledModel, ANewDoorStartsFromItsGroup) {
    PredictorConfig c;
    c.pooled.door_group = {{1, "office"}, {2, "office"}, {3, "kitchen"}};
    PooledModel m(c);
    feed(m, 1, at(0, 0), at(5, 0), minutes(10), open_10_to_12_on_weekdays);
    EXPECT_GT(m.p_open(2, at(7, 11)), 0.8);  // same kind, never measured
    EXPECT_LT(m.p_open(2, at(7, 15)), 0.2);
    EXPECT_NEAR(m.p_open(3, at(7, 11)), 0.5, 1e-9);  // another kind
}

TEST(PooledModel, ADenselyMeasuredDayDoesNotOutweighTheOtherDays) {
    // Monday to Thursday: the door open 10-12, measured every 10 minutes. Friday 10-11: a
    // closed spell, measured every minute (a fleet passing the door all the time). One look at
    // one Friday is one date of evidence, not sixty: next Friday 10:30 stays likely open.
    PooledModel m({});
    feed(m, 1, at(0, 0), at(4, 0), minutes(10), open_10_to_12_on_weekdays);
    for (int minute = 0; minute < 60; ++minute) m.observe(1, at(4, 10, minute), false);
    EXPECT_GT(m.p_open(1, at(11, 10, 30)), 0.6);
    // Monday: its own open date, and the shared profile of four open dates and one closed.
    EXPECT_GT(m.p_open(1, at(7, 10, 30)), 0.7);
}

TEST(PooledModel, FollowsDriftWithinItsHalfLife) {
    auto open_14_to_16 = [](domain::Timestamp t) {
        const auto wt = domain::week_time_of(t);
        const auto h = wt.time_of_day.count() / 3600;
        return wt.iso_weekday <= 5 && h >= 14 && h < 16;
    };
    for (bool forgetting : {true, false}) {
        PredictorConfig c;
        c.pooled.half_life = forgetting ? hours(14 * 24) : hours(0);
        PooledModel m(c);
        feed(m, 1, at(0, 0), at(28, 0), minutes(10), open_10_to_12_on_weekdays);  // 4 weeks
        feed(m, 1, at(28, 0), at(42, 0), minutes(10), open_14_to_16);             // one half-life
        const double now_open = m.p_open(1, at(42, 15));
        const double was_open = m.p_open(1, at(42, 11));
        if (forgetting) {
            EXPECT_GT(now_open, 0.5);
            EXPECT_LT(was_open, 0.5);
        } else {  // without forgetting, four old weeks outweigh two new ones
            EXPECT_LT(now_open, 0.5);
            EXPECT_GT(was_open, 0.5);
        }
    }
}

TEST(PeriodicModel, LearnsTheDailyAndWeeklyRhythm) {
    PeriodicModel m({});
    feed(m, 1, at(0, 0), at(14, 0), minutes(10), open_10_to_12_on_weekdays);
    EXPECT_GT(m.p_open(1, at(14, 11)), 0.7);  // Monday of week 3
    EXPECT_LT(m.p_open(1, at(14, 3)), 0.2);
    EXPECT_LT(m.p_open(1, at(19, 11)), 0.3);  // Saturday
    EXPECT_GT(m.order_of(1), 1);  // one period cannot draw a 2 h window on weekdays only
}

TEST(PeriodicModel, OrderZeroIsTheMean) {
    PredictorConfig c;
    c.periodic.default_order = 0;
    c.periodic.min_scored = 1000000;
    PeriodicModel m(c);
    for (int i = 0; i < 10; ++i) m.observe(1, at(0, 0) + hours(i), i < 3);
    EXPECT_NEAR(m.p_open(1, at(3, 5)), 0.3, 1e-12);
}

TEST(PersistenceModel, AFreshMeasurementDominatesTheNextMinutes) {
    // A door that holds each state for about an hour, open half of the time at any hour.
    std::mt19937_64 rng(7);
    std::exponential_distribution<double> dwell_h(1.0);
    std::bernoulli_distribution coin(0.5);
    PersistenceModel m({});
    auto change = at(0, 0);
    bool open = false;
    for (auto t = at(0, 0); t < at(14, 0); t += minutes(10)) {
        while (change <= t) {
            open = coin(rng);
            change += duration_cast<domain::Duration>(duration<double>(3600.0 * dwell_h(rng)));
        }
        m.observe(1, t, open);
    }
    EXPECT_GE(m.tau_s(1, true), 600.0);
    EXPECT_GE(m.tau_s(1, false), 600.0);
    const auto last = at(14, 0) - minutes(10);
    const double seen = open ? 1.0 : 0.0;
    EXPECT_NEAR(m.p_open(1, last + minutes(2)), seen, 0.15);  // "seen 2 minutes ago" counts
    // Long after (beyond max_gap): the profile alone.
    EXPECT_DOUBLE_EQ(m.p_open(1, last + hours(12)), m.profile(1).p_open(1, last + hours(12)));
    EXPECT_LT(m.uncertainty(1, last + minutes(2)), m.uncertainty(1, last + hours(3)));
}

TEST(PersistenceModel, WithoutPersistenceInTheDataItIsTheProfile) {
    // Independent coin flips every 30 min: whatever tau comes out, it must not carry a
    // measurement over to the next one (rho(30 min) < 0.1).
    std::mt19937_64 rng(3);
    std::bernoulli_distribution coin(0.5);
    PersistenceModel m({});
    for (auto t = at(0, 0); t < at(21, 0); t += minutes(30)) m.observe(1, t, coin(rng));
    for (bool open : {true, false}) EXPECT_LT(std::exp(-1800.0 / m.tau_s(1, open)), 0.1) << open;
}

TEST(AutoModel, PicksPersistenceOnPersistentDoorsAndLearnsProfiles) {
    // Door 1 holds random states for about an hour; door 2 follows a fixed weekday profile.
    std::mt19937_64 rng(11);
    std::exponential_distribution<double> dwell_h(1.0);
    std::bernoulli_distribution coin(0.5);
    AutoModel m({});
    auto change = at(0, 0);
    bool open = false;
    for (auto t = at(0, 0); t < at(14, 0); t += minutes(10)) {
        while (change <= t) {
            open = coin(rng);
            change += duration_cast<domain::Duration>(duration<double>(3600.0 * dwell_h(rng)));
        }
        m.observe(1, t, open);
        m.observe(2, t, open_10_to_12_on_weekdays(t));
    }
    EXPECT_EQ(m.chosen(1).name(), "persistence") << m.describe(1);
    EXPECT_GT(m.p_open(2, at(14, 11)), 0.8) << m.describe(2);
    EXPECT_LT(m.p_open(2, at(14, 15)), 0.2) << m.describe(2);
    EXPECT_FALSE(m.describe(2).empty());
}

TEST(Predictor, OpenOverAWindowIsTheMeanOverTheArrival) {
    PooledModel m({});
    feed(m, 1, at(0, 0), at(5, 0), minutes(10), open_10_to_12_on_weekdays);
    const double inside = m.p_open(1, at(7, 11, 30));   // the slot 11:00-12:00
    const double outside = m.p_open(1, at(7, 12, 30));  // the slot 12:00-13:00
    ASSERT_GT(inside - outside, 0.5);
    // Arrival anywhere in 11:00-13:00: half inside the open window, half outside.
    EXPECT_NEAR(m.p_open_over(1, at(7, 11), at(7, 13)), 0.5 * (inside + outside), 0.02);
    EXPECT_DOUBLE_EQ(m.p_open_over(1, at(7, 11), at(7, 11)), m.p_open(1, at(7, 11)));
    EXPECT_DOUBLE_EQ(m.p_open_over(1, at(7, 11), at(7, 10)), m.p_open(1, at(7, 11)));
}

// The rule p_open_over documents, from p_open alone: models that answer a window faster
// (persistence, auto) must give the same number.
double mean_over_by_the_rule(const Predictor& m, domain::DoorId door, domain::Timestamp b,
                             domain::Timestamp e) {
    if (e <= b) return m.p_open(door, b);
    const auto steps = std::max<long>(1, static_cast<long>((e - b) / minutes(1)));
    const auto step = (e - b) / steps;
    double sum = 0.5 * (m.p_open(door, b) + m.p_open(door, e));
    for (long i = 1; i < steps; ++i) sum += m.p_open(door, b + step * i);
    return sum / static_cast<double>(steps);
}

TEST(Predictor, EveryModelsWindowIsTheMeanOfItsOwnAnswers) {
    std::mt19937_64 rng(5);
    std::exponential_distribution<double> dwell_h(2.0);
    std::bernoulli_distribution coin(0.5);
    std::uniform_int_distribution<int> second(0, 7 * 86400);
    std::uniform_int_distribution<int> width_s(0, 3 * 3600);
    for (const auto& name : predictor_names()) {
        auto m = make_predictor(name, {});
        ASSERT_TRUE(m.ok()) << name;
        auto change = at(0, 0);
        bool open = false;
        // Door 1 is sticky, door 2 follows a weekday profile: persistence, pooled and periodic
        // profiles all get to answer; the windows start before, at and after the last
        // measurement, cross slot boundaries and run past max_gap.
        for (auto t = at(0, 0); t < at(10, 0); t += minutes(7)) {
            while (change <= t) {
                open = coin(rng);
                change += duration_cast<domain::Duration>(duration<double>(3600.0 * dwell_h(rng)));
            }
            (*m)->observe(1, t, open);
            (*m)->observe(2, t, open_10_to_12_on_weekdays(t));
        }
        for (int i = 0; i < 200; ++i) {
            const auto b = at(9, 0) + std::chrono::seconds(second(rng));
            const auto e = b + std::chrono::seconds(width_s(rng));
            for (domain::DoorId door : {1, 2, 3}) {
                EXPECT_DOUBLE_EQ((*m)->p_open_over(door, b, e), mean_over_by_the_rule(**m, door, b, e))
                    << name << " door " << door << " window " << i;
            }
        }
    }
}

TEST(Predictor, UncertaintyShrinksWithEvidence) {
    for (const auto& name : predictor_names()) {
        auto m = make_predictor(name, {});
        ASSERT_TRUE(m.ok());
        const double before = (*m)->uncertainty(1, at(7, 11));
        feed(**m, 1, at(0, 0), at(7, 0), minutes(10), open_10_to_12_on_weekdays);
        EXPECT_LT((*m)->uncertainty(1, at(7, 11)), before) << name;
        EXPECT_GE((*m)->uncertainty(1, at(7, 11)), 0.0) << name;
        EXPECT_LE(before, 0.5) << name;
    }
}

TEST(PredictorFactory, KnowsItsModelsAndRejectsOthers) {
    for (const auto& name : predictor_names()) {
        auto m = make_predictor(name, {});
        ASSERT_TRUE(m.ok()) << name;
        EXPECT_EQ((*m)->name(), name);
    }
    EXPECT_EQ(default_predictor_name(), "auto");
    auto bad = make_predictor("fremen", {});
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(bad.status().message().find("'fremen'"), std::string::npos);
    EXPECT_NE(bad.status().message().find("pooled"), std::string::npos);
}

TEST(PredictorConfig, ErrorsNameTheFieldAndTheValue) {
    PredictorConfig c;
    EXPECT_TRUE(validate(c).ok());
    c.pooled.slot_length = minutes(7);
    auto s = validate(c);
    EXPECT_NE(s.message().find("pooled.slot_length"), std::string::npos) << s;
    EXPECT_NE(s.message().find("7"), std::string::npos) << s;
    c = {};
    c.pooled.weekday_pseudo_count = -1;
    s = validate(c);
    EXPECT_NE(s.message().find("pooled.weekday_pseudo_count"), std::string::npos) << s;
    EXPECT_NE(s.message().find("-1"), std::string::npos) << s;
    c = {};
    c.prior_open = 1.5;
    EXPECT_NE(validate(c).message().find("prior_open"), std::string::npos);
    c = {};
    c.periodic.max_order = 50;
    EXPECT_NE(validate(c).message().find("periodic.max_order"), std::string::npos);
    c = {};
    c.persistence.max_gap = minutes(0);
    EXPECT_NE(validate(c).message().find("persistence.max_gap"), std::string::npos);
    c = {};
    c.slot.pseudo_count = -2;
    auto m = make_predictor("slot", c);
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.status().message().find("slot.pseudo_count"), std::string::npos);
}

}  // namespace
}  // namespace roomwise::prediction
