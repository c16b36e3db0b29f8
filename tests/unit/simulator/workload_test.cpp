#include <gtest/gtest.h>

#include "simulator/workload.hpp"

namespace roomwise::sim {
namespace {

// A 10 m x 6 m building at 0.1 m: outer walls, a wall at y = 3 with a 1 m door gap, the room
// below it and a corridor above, and a pillar in the room.
common::Building small_building() {
    const int w = 100;
    const int h = 60;
    std::vector<int8_t> v(static_cast<std::size_t>(w * h), 0);
    auto set = [&](int c, int r, int8_t value) { v[static_cast<std::size_t>(r * w + c)] = value; };
    for (int c = 0; c < w; ++c) {
        set(c, 0, 100);
        set(c, h - 1, 100);
        if (c < 45 || c >= 55) set(c, 30, 100);  // row 30 is y = 2.95 .. 3.05
    }
    for (int r = 0; r < h; ++r) {
        set(0, r, 100);
        set(w - 1, r, 100);
    }
    for (int r = 40; r < 45; ++r) {
        for (int c = 20; c < 25; ++c) set(c, r, 100);  // pillar at x 2..2.5, y 1.5..2
    }
    set(70, 10, -1);  // an unknown cell in the corridor
    common::Building b{"small", common::OccupancyGrid(0, 0, 0.1, w, h, v), {}, {}, {}};
    b.rooms.push_back({1, "Room", "office", 0.0, 10.0, 0.0, 2.95});
    return b;
}

TEST(OccupancyGrid, DecodesRunLengthsWithRowZeroAtTheTop) {
    // 3 x 2: top row free, bottom row occupied except its last cell.
    auto g = common::OccupancyGrid::from_rle(0, 0, 1.0, 3, 2, {0, 3, 100, 2, 0, 1});
    ASSERT_TRUE(g.ok()) << g.status().message();
    EXPECT_EQ(g->value(*g->cell_of({0.5, 1.5})), 0);
    EXPECT_EQ(g->value(*g->cell_of({0.5, 0.5})), 100);
    EXPECT_EQ(g->value(*g->cell_of({2.5, 0.5})), 0);
    EXPECT_FALSE(g->cell_of({3.5, 0.5}).has_value());
    EXPECT_FALSE(common::OccupancyGrid::from_rle(0, 0, 1.0, 3, 2, {0, 5}).ok());
    EXPECT_FALSE(common::OccupancyGrid::from_rle(0, 0, 1.0, 3, 2, {0, 7}).ok());
}

TEST(FreePointSampler, PointsStayInFreeCellsAwayFromWalls) {
    const auto b = small_building();
    FreePointSampler sampler(b, 0.5);
    EXPECT_GT(sampler.room_cell_count(), 0U);
    EXPECT_GT(sampler.corridor_cell_count(), 0U);
    std::mt19937_64 rng(3);
    int in_room = 0;
    for (int i = 0; i < 2000; ++i) {
        const auto p = sampler.sample(rng, 0.7);
        ASSERT_TRUE(p.has_value());
        const auto cell = b.grid.cell_of(*p);
        ASSERT_TRUE(cell.has_value());
        // Every cell within 0.45 m is free (0.5 m less half a cell of rounding).
        for (int dr = -4; dr <= 4; ++dr) {
            for (int dc = -4; dc <= 4; ++dc) {
                if (dr * dr + dc * dc > 20) continue;
                ASSERT_EQ(b.grid.value({cell->col + dc, cell->row + dr}), 0)
                    << "(" << p->x_m << ", " << p->y_m << ") is near a wall";
            }
        }
        in_room += b.rooms[0].contains(*p) ? 1 : 0;
    }
    EXPECT_NEAR(in_room / 2000.0, 0.7, 0.05);
}

TEST(FreePointSampler, OnlyPointsReachableFromAStation) {
    // The small building with the door gap walled up: the room is free but closed off.
    auto b = small_building();
    std::vector<int8_t> v;
    for (int r = 0; r < b.grid.height(); ++r) {
        for (int c = 0; c < b.grid.width(); ++c) v.push_back(b.grid.value({c, r}));
    }
    for (int c = 45; c < 55; ++c) v[static_cast<std::size_t>(30 * b.grid.width() + c)] = 100;
    b.grid = common::OccupancyGrid(0, 0, 0.1, b.grid.width(), b.grid.height(), v);
    b.stations.push_back({1, "Station", {8.0, 5.0}});  // in the corridor
    FreePointSampler closed(b, 0.5);
    EXPECT_EQ(closed.room_cell_count(), 0U) << "the room cannot be reached";
    EXPECT_GT(closed.corridor_cell_count(), 0U);
    std::mt19937_64 rng(5);
    for (int i = 0; i < 200; ++i) {
        const auto p = closed.sample(rng, 0.7);
        ASSERT_TRUE(p.has_value());
        EXPECT_FALSE(b.rooms[0].contains(*p)) << "falls back to the corridor";
    }
    // With the door open again the room is reachable through the 1 m gap.
    const auto open = small_building();
    auto with_station = open;
    with_station.stations.push_back({1, "Station", {8.0, 5.0}});
    EXPECT_GT(FreePointSampler(with_station, 0.5).room_cell_count(), 0U);
    EXPECT_EQ(FreePointSampler(with_station, 0.5).room_cell_count(),
              FreePointSampler(open, 0.5).room_cell_count());
}

TEST(WorkloadGenerator, PoissonRateChainsAndPriorities) {
    const auto b = small_building();
    WorkloadConfig c;
    c.tasks_per_hour = 60;
    c.seed = 5;
    WorkloadGenerator gen(c, b);
    const domain::Timestamp t0 = std::chrono::sys_days{std::chrono::year{2020} / 6 / 1};
    EXPECT_TRUE(gen.due(t0).empty());
    std::size_t n = 0;
    std::size_t chains = 0;
    for (int minute = 1; minute <= 600; ++minute) {
        for (const auto& s : gen.due(t0 + std::chrono::minutes{minute})) {
            ++n;
            EXPECT_GE(s.priority, 2);
            EXPECT_LE(s.priority, 4);
            if (s.points.size() > 1) {
                ++chains;
                EXPECT_LE(s.points.size(), 4U);
            }
            for (const auto& p : s.points) EXPECT_TRUE(b.grid.is_free(p, 0.45));
        }
    }
    EXPECT_NEAR(static_cast<double>(n), 600.0, 90.0);  // 10 h at 60 / h
    EXPECT_NEAR(static_cast<double>(chains) / static_cast<double>(n), 0.2, 0.06);
}

// The fleet bench's soak (--room-fraction 0): no task waits for a door.
TEST(WorkloadGenerator, RoomFractionZeroPutsEveryPointInTheCorridor) {
    const auto b = small_building();
    for (const double fraction : {0.0, 1.0}) {
        WorkloadConfig c;
        c.tasks_per_hour = 120;
        c.room_fraction = fraction;
        WorkloadGenerator gen(c, b);
        const domain::Timestamp t0 = std::chrono::sys_days{std::chrono::year{2020} / 6 / 1};
        (void)gen.due(t0);
        std::size_t points = 0;
        for (int minute = 1; minute <= 120; ++minute) {
            for (const auto& s : gen.due(t0 + std::chrono::minutes{minute})) {
                for (const auto& p : s.points) {
                    ++points;
                    EXPECT_EQ(b.room_at(p) != nullptr, fraction == 1.0) << p.x_m << ", " << p.y_m;
                }
            }
        }
        EXPECT_GT(points, 100U);
    }
}

domain::Timestamp june_first() { return std::chrono::sys_days{std::chrono::year{2020} / 6 / 1}; }

/// 120 submissions per hour, seed 9, arrivals counted from `t0`.
WorkloadConfig from_fixed_start(domain::Timestamp t0) {
    WorkloadConfig c;
    c.tasks_per_hour = 120;
    c.seed = 9;
    c.start = t0;
    return c;
}

TEST(WorkloadGenerator, FromAFixedStartALateOrSlowCallerGetsEveryArrival) {
    // The same seed polled every minute, or once after 10 h and then in bursts: the same tasks.
    const auto b = small_building();
    const domain::Timestamp t0 = june_first();
    const WorkloadConfig c = from_fixed_start(t0);
    WorkloadGenerator steady(c, b), late(c, b);
    std::vector<Submission> a, z;
    const auto end = t0 + std::chrono::hours{10};
    for (int minute = 1; minute <= 600; ++minute) {
        for (auto& s : steady.due(t0 + std::chrono::minutes{minute})) a.push_back(std::move(s));
    }
    for (int call = 0; call < 100; ++call) {
        auto batch = late.due(end);
        EXPECT_LE(batch.size(), WorkloadGenerator::kMaxPerCall);
        for (auto& s : batch) z.push_back(std::move(s));
    }
    ASSERT_GT(a.size(), WorkloadGenerator::kMaxPerCall * 5) << "enough to need several calls";
    ASSERT_EQ(a.size(), z.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].points.size(), z[i].points.size());
        EXPECT_EQ(a[i].priority, z[i].priority);
        EXPECT_DOUBLE_EQ(a[i].points[0].x_m, z[i].points[0].x_m);
    }
}

TEST(WorkloadGenerator, AShareOfSubmissionsGetsADeadlineAndTheTasksStayTheSame) {
    const auto b = small_building();
    const domain::Timestamp t0 = june_first();
    const WorkloadConfig c = from_fixed_start(t0);
    WorkloadConfig with = c;
    with.deadline_fraction = 0.3;
    with.deadline_min = 20;
    WorkloadGenerator plain(c, b), timed(with, b);
    std::vector<Submission> a, z;
    for (int minute = 1; minute <= 600; ++minute) {
        const auto now = t0 + std::chrono::minutes{minute};
        for (auto& s : plain.due(now)) a.push_back(std::move(s));
        for (auto& s : timed.due(now)) {
            if (s.deadline) {
                // 20 minutes after its arrival, which is in the minute before this call.
                EXPECT_GT(*s.deadline, now + std::chrono::minutes{19});
                EXPECT_LE(*s.deadline, now + std::chrono::minutes{20});
            }
            z.push_back(std::move(s));
        }
    }
    ASSERT_EQ(a.size(), z.size());
    std::size_t with_deadline = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_FALSE(a[i].deadline);  // the default gives none
        if (z[i].deadline) ++with_deadline;
        ASSERT_EQ(a[i].points.size(), z[i].points.size());
        EXPECT_EQ(a[i].priority, z[i].priority);
        EXPECT_DOUBLE_EQ(a[i].points[0].x_m, z[i].points[0].x_m);
    }
    EXPECT_NEAR(static_cast<double>(with_deadline) / static_cast<double>(z.size()), 0.3, 0.06);
}

}  // namespace
}  // namespace roomwise::sim

namespace roomwise::sim {
namespace {

TEST(CorridorPoints, DefaultStartPointsAreFreeCorridorPointsApart) {
    const auto b = small_building();
    const auto points = common::corridor_points(b, 4, 0.5, 1.5);
    ASSERT_EQ(points.size(), 4U);
    for (std::size_t i = 0; i < points.size(); ++i) {
        EXPECT_EQ(b.room_at(points[i]), nullptr);
        EXPECT_TRUE(b.grid.is_free(points[i], 0.5));
        for (std::size_t j = 0; j < i; ++j) EXPECT_GE(domain::distance_m(points[i], points[j]), 1.5);
    }
}

}  // namespace
}  // namespace roomwise::sim
