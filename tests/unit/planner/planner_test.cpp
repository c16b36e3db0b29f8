#include "planner/planner.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "world/world.hpp"

namespace roomwise::planner {
namespace {

using domain::Point2;
using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kData = ROOMWISE_TEST_DATA_DIR;
const std::string kOffice = std::string(ROOMWISE_OFFICE_DIR) + "/building.yaml";

world::World load(const std::string& path) {
    auto w = world::load_world(path);
    EXPECT_TRUE(w.ok()) << w.status();
    return std::move(*w);
}

PlannerConfig test_config() {
    PlannerConfig c;
    c.fallback_time_s = 0.2;
    return c;
}

// Every segment sampled every 5 mm against the inflated grid.
void expect_collision_free(const world::CollisionGrid& g, const domain::Trajectory& t) {
    ASSERT_FALSE(t.empty());
    for (std::size_t i = 1; i < t.size(); ++i) {
        const Point2 a = t[i - 1].position;
        const Point2 b = t[i].position;
        const int n = std::max(1, static_cast<int>(std::ceil(domain::distance_m(a, b) / 0.005)));
        for (int k = 0; k <= n; ++k) {
            const double s = static_cast<double>(k) / n;
            const Point2 p{a.x_m + s * (b.x_m - a.x_m), a.y_m + s * (b.y_m - a.y_m)};
            ASSERT_TRUE(g.is_free(p)) << "segment " << i << " hits (" << p.x_m << ", " << p.y_m << ")";
        }
    }
}

// Headings follow the segments.
void expect_headings_along_segments(const domain::Trajectory& t) {
    for (std::size_t i = 1; i < t.size(); ++i) {
        const double yaw = std::atan2(t[i].position.y_m - t[i - 1].position.y_m,
                                      t[i].position.x_m - t[i - 1].position.x_m);
        EXPECT_NEAR(std::remainder(t[i].orientation.yaw_rad() - yaw, 2 * M_PI), 0.0, 1e-9);
    }
}

Point2 centre(const domain::Room& r) {
    return {(r.x_min_m + r.x_max_m) / 2, (r.y_min_m + r.y_max_m) / 2};
}

class OfficePlanner : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        world_ = std::make_unique<world::World>(load(kOffice));
        planner_ = std::make_unique<Planner>(*world_, test_config());
    }
    static void TearDownTestSuite() {
        planner_.reset();
        world_.reset();
    }
    static std::unique_ptr<world::World> world_;
    static std::unique_ptr<Planner> planner_;
};
std::unique_ptr<world::World> OfficePlanner::world_;
std::unique_ptr<Planner> OfficePlanner::planner_;

// check_reachable answers from the roadmap's components, without a search: it must agree with
// the estimate (a search and a route) on every pair. Every free point of the office is
// reachable; the unreachable side (both refuse) is Planner.DisconnectedRegionIsNotFound below.
TEST_F(OfficePlanner, ReachabilityAgreesWithTheEstimate) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> x(0.0, 50.0), y(0.0, 20.0);
    int reachable = 0;
    for (int i = 0; i < 200; ++i) {
        const Point2 a{x(rng), y(rng)}, b{x(rng), y(rng)};
        const auto st = planner_->check_reachable(a, b);
        if (st.code() == absl::StatusCode::kInvalidArgument) continue;  // a point in a wall
        const bool estimated = planner_->estimate(a, b).has_value();
        EXPECT_EQ(st.ok(), estimated) << st << " from (" << a.x_m << ", " << a.y_m << ") to ("
                                      << b.x_m << ", " << b.y_m << ")";
        if (st.ok()) ++reachable;
    }
    EXPECT_GT(reachable, 20);
}

TEST_F(OfficePlanner, RoadmapIsBuiltQuickly) {
    const auto s = planner_->roadmap_stats();
    EXPECT_GT(s.vertices, 1000u);
    EXPECT_GT(s.edges, s.vertices);
    EXPECT_EQ(s.static_targets, 16u + 16u + 3u);  // doors, portals, stations
    EXPECT_LT(s.build_time.count(), 2.0);
}

TEST_F(OfficePlanner, GoalInEveryRoomIsReachableFromTheCorridorThroughItsDoor) {
    const Point2 corridor{25.0, 10.0};
    for (const auto& room : world_->building.rooms) {
        const Point2 goal = centre(room);
        EXPECT_TRUE(planner_->check_reachable(corridor, goal).ok()) << room.name;
        const auto t = planner_->plan(corridor, goal);
        ASSERT_TRUE(t.ok()) << room.name << ": " << t.status();
        expect_collision_free(planner_->collision_grid(), *t);
        expect_headings_along_segments(*t);
        EXPECT_EQ(t->front().position, corridor);
        EXPECT_EQ(t->back().position, goal);
        // The path enters the room through the doorway: the waypoint before the first one inside
        // the room is in the corridor within 1.5 m of the door's sensing point.
        const auto* door = world_->building.door_of_room(room.id);
        ASSERT_NE(door, nullptr);
        std::size_t first_inside = 0;
        while (first_inside < t->size() && !room.contains((*t)[first_inside].position)) ++first_inside;
        ASSERT_GT(first_inside, 0u);
        ASSERT_LT(first_inside, t->size());
        const auto before = (*t)[first_inside - 1].position;
        const auto after = (*t)[first_inside].position;
        // Where the segment crosses the room's corridor-side edge, it is within the doorway.
        const double edge_y = door->position.y_m < room.y_min_m ? room.y_min_m : room.y_max_m;
        const double s = (edge_y - before.y_m) / (after.y_m - before.y_m);
        const double cross_x = before.x_m + s * (after.x_m - before.x_m);
        EXPECT_NEAR(cross_x, door->position.x_m, 0.55) << room.name;
    }
}

TEST_F(OfficePlanner, EstimatesMatchPerCandidateOmplPaths) {
    const Point2 from{2.0, 10.0};
    std::vector<Point2> targets;
    for (const auto& r : world_->building.rooms) targets.push_back(centre(r));
    for (const auto& d : world_->building.doors) targets.push_back(d.position);
    const auto est = planner_->estimate_many(from, targets);
    ASSERT_EQ(est.size(), targets.size());
    for (std::size_t i = 0; i < targets.size(); ++i) {
        ASSERT_TRUE(est[i].has_value()) << i;
        const auto ref = planner_->plan_without_roadmap(from, targets[i], 1.0);
        ASSERT_TRUE(ref.ok()) << ref.status();
        const double ref_len = path_length_m(*ref);
        if (std::abs(est[i]->length_m - ref_len) > 0.08 * ref_len) {
            for (const auto& wp : *ref) std::cerr << "(" << wp.position.x_m << "," << wp.position.y_m << ") ";
            std::cerr << "\n";
        }
        EXPECT_LE(est[i]->length_m, 1.05 * ref_len) << "target " << i;
        EXPECT_GE(est[i]->length_m, 0.9 * ref_len) << "target " << i;
        EXPECT_GE(est[i]->length_m, domain::distance_m(from, targets[i]) - 1e-9);
        // Battery and duration follow from length and rotation.
        EXPECT_NEAR(est[i]->battery_pct, 0.05 * est[i]->length_m + 0.02 * est[i]->rotation_rad, 1e-9);
        EXPECT_NEAR(est[i]->duration_s, est[i]->length_m / 0.5 + est[i]->rotation_rad / 1.0, 1e-9);
    }
}

TEST_F(OfficePlanner, CoarseEstimatesAreNeverCheaperAndReachTheSameTargets) {
    // Seeded random free points as starts and targets, as the allocator benchmark uses.
    std::mt19937 rng(7);
    const auto lo = world_->grid.origin();
    const auto hi = world_->grid.max_corner();
    std::uniform_real_distribution<double> ux(lo.x_m, hi.x_m);
    std::uniform_real_distribution<double> uy(lo.y_m, hi.y_m);
    auto free_point = [&] {
        Point2 p;
        do {
            p = {ux(rng), uy(rng)};
        } while (!planner_->collision_grid().is_free(p));
        return p;
    };
    std::vector<Point2> targets;
    for (int i = 0; i < 200; ++i) targets.push_back(free_point());
    double sum_rel = 0.0;
    int n = 0;
    for (int s = 0; s < 5; ++s) {
        const Point2 from = free_point();
        const auto coarse = planner_->estimate_many_coarse(from, targets);
        const auto exact = planner_->estimate_many(from, targets);
        ASSERT_EQ(coarse.size(), exact.size());
        for (std::size_t i = 0; i < targets.size(); ++i) {
            ASSERT_EQ(coarse[i].has_value(), exact[i].has_value()) << i;
            if (!exact[i]) continue;
            EXPECT_GE(coarse[i]->length_m, exact[i]->length_m - 1e-9) << i;
            // Rotation may differ by rounding where a corner is cut into two turns.
            EXPECT_GE(coarse[i]->battery_pct, exact[i]->battery_pct - 1e-3) << i;
            EXPECT_GE(coarse[i]->length_m, domain::distance_m(from, targets[i]) - 1e-9);
            if (exact[i]->length_m > 1.0) {
                sum_rel += coarse[i]->length_m / exact[i]->length_m - 1.0;
                ++n;
            }
        }
    }
    ASSERT_GT(n, 500);
    // docs/planner.md: the coarse route is a few percent longer on average.
    EXPECT_LT(sum_rel / n, 0.06);
}

TEST_F(OfficePlanner, PlannedTrajectoryCostsAboutTheEstimate) {
    const Point2 from{47.0, 10.5};
    const Point2 to{3.0, 3.0};
    const auto est = planner_->estimate(from, to);
    ASSERT_TRUE(est.has_value());
    const auto t = planner_->plan(from, to);
    ASSERT_TRUE(t.ok()) << t.status();
    EXPECT_NEAR(path_length_m(*t), est->length_m, 0.05 * est->length_m);
    EXPECT_LE(path_length_m(*t), est->length_m + 1e-6);  // simplification only shortens
}

TEST_F(OfficePlanner, InvalidGoalsAreErrorValuesNamingThePoint) {
    const Point2 from{25.0, 10.0};
    const auto wall = planner_->plan(from, {5.0, 8.5});
    ASSERT_FALSE(wall.ok());
    EXPECT_EQ(wall.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(std::string(wall.status().message()), AllOf(HasSubstr("goal"), HasSubstr("(5.000, 8.500)")));
    const auto off = planner_->check_reachable(from, {60.0, 10.0});
    EXPECT_THAT(std::string(off.message()), AllOf(HasSubstr("outside the map"), HasSubstr("60.000")));
    const auto bad_start = planner_->plan({5.0, 5.0 + 1000}, {3.0, 3.0});
    EXPECT_THAT(std::string(bad_start.status().message()), HasSubstr("start"));
    const Point2 targets[] = {{5.0, 8.5}, {60.0, 10.0}, {3.0, 3.0}};
    const auto est = planner_->estimate_many(from, targets);
    EXPECT_FALSE(est[0].has_value());
    EXPECT_FALSE(est[1].has_value());
    EXPECT_TRUE(est[2].has_value());
}

TEST_F(OfficePlanner, StartTouchingAWallIsSnapped) {
    const auto t = planner_->plan({25.0, 8.7}, {25.0, 11.0});  // 0.1 m from the corridor wall
    ASSERT_TRUE(t.ok()) << t.status();
    EXPECT_EQ(t->front().position, (Point2{25.0, 8.7}));
}

TEST_F(OfficePlanner, PlanChainCarriesHeadings) {
    const Point2 goals[] = {{3.0, 3.0}, {45.0, 15.0}, {25.0, 10.0}};
    const auto legs = planner_->plan_chain({30.0, 10.0, M_PI}, goals);
    ASSERT_TRUE(legs.ok()) << legs.status();
    ASSERT_EQ(legs->size(), 3u);
    EXPECT_NEAR((*legs)[0].front().orientation.yaw_rad(), M_PI, 1e-9);
    for (std::size_t i = 1; i < legs->size(); ++i) {
        EXPECT_NEAR((*legs)[i].front().orientation.yaw_rad(),
                    (*legs)[i - 1].back().orientation.yaw_rad(), 1e-9);
        EXPECT_EQ((*legs)[i].front().position, (*legs)[i - 1].back().position);
    }
    for (const auto& leg : *legs) expect_collision_free(planner_->collision_grid(), leg);
}

TEST_F(OfficePlanner, ConcurrentEstimatesAgreeAndPairCacheIsConsistent) {
    std::vector<Point2> targets;
    for (int i = 0; i < 200; ++i) targets.push_back({1.0 + 0.24 * i, i % 2 == 0 ? 4.0 : 16.0});
    const Point2 from{10.0, 10.0};
    const auto reference = planner_->estimate_many(from, targets);
    std::vector<std::vector<std::optional<domain::TravelCost>>> results(4);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] { results[static_cast<std::size_t>(t)] = planner_->estimate_many(from, targets); });
    }
    for (auto& th : threads) th.join();
    for (const auto& r : results) {
        ASSERT_EQ(r.size(), reference.size());
        for (std::size_t i = 0; i < r.size(); ++i) {
            ASSERT_EQ(r[i].has_value(), reference[i].has_value());
            if (r[i]) {
                EXPECT_DOUBLE_EQ(r[i]->length_m, reference[i]->length_m);
            }
        }
    }
    for (int i = 0; i < 2; ++i) {  // second call hits the pair cache
        const auto e = planner_->estimate(from, targets[5]);
        ASSERT_TRUE(e.has_value());
        EXPECT_DOUBLE_EQ(e->length_m, reference[5]->length_m);
    }
}

TEST(Planner, DeterministicUnderASeed) {
    const auto w = load(kData + "/l_building/building.yaml");
    const Planner a(w, test_config());
    const Planner b(w, test_config());
    EXPECT_EQ(a.roadmap_stats().vertices, b.roadmap_stats().vertices);
    EXPECT_EQ(a.roadmap_stats().edges, b.roadmap_stats().edges);
    const Point2 targets[] = {{7.0, 4.0}, {3.0, 13.0}, {12.0, 0.5}};
    const auto ea = a.estimate_many({-0.6, 0.4}, targets);
    const auto eb = b.estimate_many({-0.6, 0.4}, targets);
    for (std::size_t i = 0; i < 3; ++i) {
        ASSERT_TRUE(ea[i] && eb[i]);
        EXPECT_DOUBLE_EQ(ea[i]->length_m, eb[i]->length_m);
    }
}

TEST(Planner, BatchesAskedAgainFromAStartGiveTheFirstAnswersBitForBit) {
    // A search remembers its targets' costs: coarse and exact batches asked again from the same
    // start, overlapping and in another order, must give what a planner asked each batch once
    // (fresh, on the same roadmap) gives, and coarse and exact must not be mixed up.
    const auto w = load(kOffice);
    auto memo_config = test_config();
    memo_config.roadmap.max_costs_per_search = 4096;  // off by default (the server's setting)
    const Planner warm(w, memo_config);
    std::mt19937 rng(11);
    const auto lo = w.grid.origin();
    const auto hi = w.grid.max_corner();
    std::uniform_real_distribution<double> ux(lo.x_m, hi.x_m);
    std::uniform_real_distribution<double> uy(lo.y_m, hi.y_m);
    std::vector<Point2> points;
    while (points.size() < 60) {
        const Point2 p{ux(rng), uy(rng)};
        if (warm.collision_grid().is_free(p) || points.size() % 10 == 0) points.push_back(p);
    }
    const auto bits = [](const std::optional<domain::TravelCost>& c) {
        return c ? std::vector<double>{c->length_m, c->rotation_rad, c->battery_pct, c->duration_s}
                 : std::vector<double>{};
    };
    const Point2 from = points.front();
    for (int round = 0; round < 4; ++round) {
        std::vector<Point2> batch(points.begin() + 5 * round, points.begin() + 5 * round + 30);
        if (round % 2 == 1) std::reverse(batch.begin(), batch.end());
        const bool coarse = round % 2 == 0;
        const auto got = coarse ? warm.estimate_many_coarse(from, batch) : warm.estimate_many(from, batch);
        const auto again = coarse ? warm.estimate_many(from, batch) : warm.estimate_many_coarse(from, batch);
        const Planner fresh(w, test_config());
        const auto want = coarse ? fresh.estimate_many_coarse(from, batch) : fresh.estimate_many(from, batch);
        const Planner fresh_other(w, test_config());
        const auto want_again = coarse ? fresh_other.estimate_many(from, batch)
                                       : fresh_other.estimate_many_coarse(from, batch);
        for (std::size_t i = 0; i < batch.size(); ++i) {
            EXPECT_EQ(bits(got[i]), bits(want[i])) << "round " << round << " target " << i;
            EXPECT_EQ(bits(again[i]), bits(want_again[i])) << "round " << round << " target " << i;
        }
    }
}

/// `count` random points free for the robot in `w`, drawn with `seed`.
std::vector<Point2> free_points(const world::World& w, const Planner& p, unsigned seed,
                                std::size_t count) {
    std::mt19937 rng(seed);
    const auto lo = w.grid.origin();
    const auto hi = w.grid.max_corner();
    std::uniform_real_distribution<double> ux(lo.x_m, hi.x_m);
    std::uniform_real_distribution<double> uy(lo.y_m, hi.y_m);
    std::vector<Point2> points;
    while (points.size() < count) {
        const Point2 q{ux(rng), uy(rng)};
        if (p.collision_grid().is_free(q)) points.push_back(q);
    }
    return points;
}

/// Every field of a cost, for bit-for-bit comparisons (empty: no route).
std::vector<double> cost_bits(const std::optional<domain::TravelCost>& c) {
    return c ? std::vector<double>{c->length_m, c->rotation_rad, c->battery_pct, c->duration_s}
             : std::vector<double>{};
}

TEST(Planner, RememberedVertexSightGivesTheSameCostsBitForBit) {
    // The vertex-pair line-of-sight table (on by default) must not change a single bit of any
    // cost against a planner that walks the grid for every check; asked twice, so the second
    // round is answered from the filled table. (Trajectories are not compared: plan()'s OMPL
    // shortcutting draws from a per-instance RNG, so two planners differ anyway.)
    const auto w = load(kOffice);
    auto walk_config = test_config();
    walk_config.roadmap.max_sight_vertices = 0;
    const Planner table(w, test_config());
    const Planner walk(w, walk_config);
    const auto points = free_points(w, table, 23, 40);
    const auto bits = cost_bits;
    int routed = 0;
    for (int round = 0; round < 2; ++round) {
        for (std::size_t f = 0; f < 8; ++f) {
            const auto got = table.estimate_many(points[f], points);
            const auto want = walk.estimate_many(points[f], points);
            const auto got_coarse = table.estimate_many_coarse(points[f], points);
            const auto want_coarse = walk.estimate_many_coarse(points[f], points);
            for (std::size_t i = 0; i < points.size(); ++i) {
                ASSERT_EQ(bits(got[i]), bits(want[i])) << "from " << f << " to " << i;
                ASSERT_EQ(bits(got_coarse[i]), bits(want_coarse[i])) << "from " << f << " to " << i;
                routed += got[i] ? 1 : 0;
            }
        }
    }
    EXPECT_GT(routed, 500);
}

TEST(Planner, RememberedSearchesHitAndEvictWithoutChangingABit) {
    // Starts asked in a cycle longer than the search cache, then again in an order that hits
    // the trees still cached: every answer must be what a planner that keeps a single tree
    // and no target costs (a fresh search each time) gives. An eviction that left the index
    // pointing at a freed tree would crash or answer from the wrong start.
    const auto w = load(kOffice);
    auto small = test_config();
    small.roadmap.max_cached_searches = 3;
    small.roadmap.max_costs_per_search = 4096;
    auto none = test_config();
    none.roadmap.max_cached_searches = 1;
    const Planner cached(w, small);
    const Planner fresh(w, none);
    const auto points = free_points(w, cached, 31, 24);
    const std::vector<Point2> targets(points.begin() + 6, points.end());
    const auto bits = cost_bits;
    const int order[] = {0, 1, 2, 3, 4, 5, 5, 4, 3, 0, 3, 4, 1, 1, 2, 0, 5, 2, 2};
    int found = 0;
    for (const int f : order) {
        const Point2 from = points[static_cast<std::size_t>(f)];
        const auto got = cached.estimate_many_coarse(from, targets);
        const auto want = fresh.estimate_many_coarse(from, targets);
        const auto got_exact = cached.estimate_many(from, targets);
        const auto want_exact = fresh.estimate_many(from, targets);
        for (std::size_t i = 0; i < targets.size(); ++i) {
            ASSERT_EQ(bits(got[i]), bits(want[i])) << "start " << f << " target " << i;
            ASSERT_EQ(bits(got_exact[i]), bits(want_exact[i])) << "start " << f << " target " << i;
            found += got[i] ? 1 : 0;
        }
    }
    EXPECT_GT(found, 200);
}

TEST(Planner, LBuildingLoadsAndPlans) {
    const auto w = load(kData + "/l_building/building.yaml");
    const Planner p(w, test_config());
    const Point2 station = w.building.station(2)->position;
    for (const auto& room : w.building.rooms) {
        const auto t = p.plan(station, centre(room));
        ASSERT_TRUE(t.ok()) << room.name << ": " << t.status();
        expect_collision_free(p.collision_grid(), *t);
        const auto e = p.estimate(station, centre(room));
        ASSERT_TRUE(e.has_value());
        EXPECT_NEAR(path_length_m(*t), e->length_m, 0.05 * e->length_m);
    }
    // From the top of the vertical leg to the far end of the horizontal one: around the L.
    const auto t = p.plan({-0.5, 13.5}, {13.0, 0.5});
    ASSERT_TRUE(t.ok()) << t.status();
    EXPECT_GT(path_length_m(*t), 24.0);
    // The unknown region is not a goal.
    EXPECT_EQ(p.check_reachable(station, {10.0, 10.0}).code(), absl::StatusCode::kInvalidArgument);
}

TEST(Planner, DisconnectedRegionIsNotFound) {
    // 6 x 3 m, a full-height wall at x = 3: two free halves with no passage.
    const int w = 60;
    const int h = 30;
    std::vector<domain::CellState> cells(static_cast<std::size_t>(w * h), domain::CellState::kFree);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            if (x == 0 || y == 0 || x == w - 1 || y == h - 1 || (x >= 29 && x <= 31)) {
                cells[static_cast<std::size_t>(y * w + x)] = domain::CellState::kOccupied;
            }
        }
    }
    world::World world;
    world.grid = domain::OccupancyGrid(w, h, 0.1, {0.0, 0.0}, cells);
    PlannerConfig cfg = test_config();
    cfg.roadmap.samples = 200;
    const Planner p(world, cfg);
    const Point2 left{1.0, 1.5};
    const Point2 right{5.0, 1.5};
    const auto st = p.check_reachable(left, right);
    EXPECT_EQ(st.code(), absl::StatusCode::kNotFound);
    EXPECT_THAT(std::string(st.message()), AllOf(HasSubstr("(5.000, 1.500)"), HasSubstr("not reachable")));
    const auto t = p.plan(left, right);
    EXPECT_EQ(t.status().code(), absl::StatusCode::kNotFound);
    EXPECT_FALSE(p.estimate(left, right).has_value());
    EXPECT_TRUE(p.estimate(left, {2.0, 2.0}).has_value());
}

}  // namespace
}  // namespace roomwise::planner
