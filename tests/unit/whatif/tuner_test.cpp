// The tuner of roomwise-whatif --tune: the spec parser, the settings it changes and the
// coordinate search, on synthetic scores (no simulation).
#include "whatif/tuner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>

#include "whatif/fleet_simulation.hpp"

namespace roomwise::whatif {
namespace {

using Point = CoordinateSearch::Point;

/// Runs the search to its end with `f` as the score; returns how many points it evaluated.
int run(CoordinateSearch& s, const std::function<double(const Point&)>& f) {
    int n = 0;
    for (auto batch = s.next_batch(); !batch.empty(); batch = s.next_batch()) {
        for (const auto& p : batch) {
            s.report(p, f(p));
            ++n;
        }
    }
    return n;
}

TEST(TuneSpec, ParsesNamesAndValues) {
    const auto spec = parse_tune_spec("min-attempt-p=0.05,0.1,0.2;observation-hold-s=300,1200");
    ASSERT_TRUE(spec.ok()) << spec.status();
    ASSERT_EQ(spec->size(), 2u);
    EXPECT_EQ((*spec)[0].name, "min-attempt-p");
    EXPECT_EQ((*spec)[0].values, (std::vector<double>{0.05, 0.1, 0.2}));
    EXPECT_EQ((*spec)[1].values, (std::vector<double>{300, 1200}));
}

TEST(TuneSpec, RefusesWhatItCannotTune) {
    for (const char* bad : {"", "min-attempt-p", "speed=1,2", "min-attempt-p=1.5",
                            "min-attempt-p=0.1,x", "min-attempt-p=", "min-attempt-p=0.1;min-attempt-p=0.2",
                            "observation-hold-s=-1", "execute.possibility=nan"}) {
        const auto spec = parse_tune_spec(bad);
        EXPECT_FALSE(spec.ok()) << "accepted '" << bad << "'";
        if (!spec.ok()) {
            EXPECT_EQ(spec.status().code(), absl::StatusCode::kInvalidArgument);
        }
    }
}

TEST(TuneSpec, EverySettingReachesTheRunsOptions) {
    for (const auto& name : tunable_names()) {
        FleetOptions o;
        const double before = tune_value(o, name);
        set_tune_value(o, name, before + 0.5);
        EXPECT_DOUBLE_EQ(tune_value(o, name), before + 0.5) << name;
        FleetOptions fresh;
        EXPECT_DOUBLE_EQ(tune_value(fresh, name), before) << name;
    }
    FleetOptions o;
    set_tune_value(o, "min-attempt-p", 0.3);
    set_tune_value(o, "reserve-battery-pct", 25);
    EXPECT_DOUBLE_EQ(o.server.expected_min_attempt_p, 0.3);
    EXPECT_DOUBLE_EQ(o.weights.thresholds.reserve_battery_pct, 25);
}

TEST(CoordinateSearch, StartsAtTheStartPointAndFindsASeparableMinimum) {
    CoordinateSearch s({{"a", {0, 1, 2, 3, 4}}, {"b", {10, 20, 30}}}, {0, 10}, 5);
    const auto first = s.next_batch();
    ASSERT_EQ(first, (std::vector<Point>{{0, 10}}));
    s.report(first[0], 100);
    // (a - 3)^2 + (b - 20)^2 / 100: the minimum at a = 3, b = 20.
    run(s, [](const Point& p) { return (p[0] - 3) * (p[0] - 3) + (p[1] - 20) * (p[1] - 20) / 100; });
    EXPECT_TRUE(s.done());
    EXPECT_EQ(s.best(), (Point{3, 20}));
}

TEST(CoordinateSearch, NeverProposesAPointTwiceAndStopsAfterARoundWithoutAMove) {
    CoordinateSearch s({{"a", {0, 1, 2}}, {"b", {0, 1, 2}}}, {1, 1}, 10);
    std::set<Point> seen;
    int n = 0;
    for (auto batch = s.next_batch(); !batch.empty(); batch = s.next_batch()) {
        for (const auto& p : batch) {
            EXPECT_TRUE(seen.insert(p).second) << "proposed twice";
            s.report(p, std::abs(p[0] - 2) + std::abs(p[1] - 0));
            ++n;
        }
    }
    EXPECT_EQ(s.best(), (Point{2, 0}));
    // Round 1 moves (a to 2, then b to 0); round 2 finds nothing better and stops.
    EXPECT_EQ(s.rounds(), 2);
    EXPECT_EQ(n, static_cast<int>(seen.size()));
    EXPECT_LE(n, 9);
}

TEST(CoordinateSearch, FollowsAnInteractionOverRoundsUpToItsLimit) {
    // The best b depends on a: round 1 reaches (1, 2), round 2 (2, 2).
    const auto f = [](const Point& p) { return (p[0] - p[1]) * (p[0] - p[1]) - 1.5 * (p[0] + p[1]); };
    CoordinateSearch once({{"a", {0, 1, 2}}, {"b", {0, 1, 2}}}, {0, 0}, 1);
    run(once, f);
    CoordinateSearch many({{"a", {0, 1, 2}}, {"b", {0, 1, 2}}}, {0, 0}, 5);
    run(many, f);
    EXPECT_EQ(once.best(), (Point{1, 2}));
    EXPECT_EQ(many.best(), (Point{2, 2}));
    EXPECT_EQ(once.rounds(), 1);
    EXPECT_GT(many.rounds(), 1);
    EXPECT_LT(f(many.best()), f(once.best()));
}

TEST(CoordinateSearch, AddsTheStartValueToItsParameter) {
    CoordinateSearch s({{"a", {1, 2}}}, {7}, 3);
    EXPECT_EQ(s.parameters()[0].values, (std::vector<double>{1, 2, 7}));
}

TEST(TuneScore, RanksFewerWastedTripsAndShorterWaitsFirstAndLostTasksLast) {
    const TuneObjective obj{5.0, 0.01};
    const TuneOutcome base{1000, 0.30, 30, 150, 1.5};
    TuneOutcome fewer_failures = base;
    fewer_failures.failed_trips_per_completed = 0.10;  // 1 minute less by the objective
    TuneOutcome faster = base;
    faster.completion_mean_min = 28;  // 2 minutes less
    TuneOutcome loses_tasks = faster;
    loses_tasks.completion_mean_min = 10;
    loses_tasks.completed = 985;  // 1.5 % fewer than the start point
    EXPECT_LT(tune_score(fewer_failures, base, obj), tune_score(base, base, obj));
    EXPECT_LT(tune_score(faster, base, obj), tune_score(fewer_failures, base, obj));
    EXPECT_FALSE(tune_feasible(loses_tasks, base, obj));
    EXPECT_GT(tune_score(loses_tasks, base, obj), tune_score(base, base, obj));
    // The table shows the objective itself, for feasible and infeasible candidates alike.
    EXPECT_DOUBLE_EQ(tune_minutes(base, obj), 30 + 5 * 0.30);
    EXPECT_DOUBLE_EQ(tune_minutes(loses_tasks, obj), 10 + 5 * 0.30);
    EXPECT_DOUBLE_EQ(tune_score(base, base, obj), tune_minutes(base, obj));
    TuneOutcome nothing = base;
    nothing.completed = 0;
    nothing.failed_trips_per_completed = std::nan("");
    EXPECT_TRUE(std::isfinite(tune_score(nothing, base, obj)));
    EXPECT_GT(tune_score(nothing, base, obj), tune_score(loses_tasks, base, obj));
}

}  // namespace
}  // namespace roomwise::whatif
