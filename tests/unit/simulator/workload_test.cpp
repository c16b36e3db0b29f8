#include <gtest/gtest.h>

#include "simulator/workload.hpp"

#include "domain/clearance_map.hpp"
#include "domain/corridor_points.hpp"

namespace roomwise::sim {
namespace {

// A 10 m x 6 m building at 0.1 m: outer walls, a wall at y = 3 with a 1 m door gap (walled up
// when `door_closed`), the room below it and a corridor above, and a pillar in the room.
domain::BuildingMap small_building(bool door_closed = false) {
    const int w = 100;
    const int h = 60;
    std::vector<domain::CellState> cells(static_cast<std::size_t>(w * h), domain::CellState::kFree);
    auto set = [&](int x, int y, domain::CellState s) { cells[static_cast<std::size_t>(y * w + x)] = s; };
    const auto wall = domain::CellState::kOccupied;
    for (int x = 0; x < w; ++x) {
        set(x, 0, wall);
        set(x, h - 1, wall);
        if (door_closed || x < 45 || x >= 55) set(x, 29, wall);  // y = 2.9 .. 3.0
    }
    for (int y = 0; y < h; ++y) {
        set(0, y, wall);
        set(w - 1, y, wall);
    }
    for (int y = 15; y < 20; ++y) {
        for (int x = 20; x < 25; ++x) set(x, y, wall);  // pillar at x 2..2.5, y 1.5..2
    }
    set(70, 49, domain::CellState::kUnknown);  // an unknown cell in the corridor
    domain::BuildingMap b{{"small", {}, {}, {}}, domain::OccupancyGrid(w, h, 0.1, {0.0, 0.0}, cells)};
    b.building.rooms.push_back({1, "Room", "office", 0.0, 10.0, 0.0, 2.95});
    return b;
}

/// Whether `p` is in a free cell at least `clearance_m` from every non-free one.
bool is_clear(const domain::BuildingMap& b, domain::Point2 p, double clearance_m) {
    const auto cell = b.grid.cell_of(p);
    return cell && domain::ClearanceMap(b.grid).is_clear(*cell, clearance_m);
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
        for (int dy = -4; dy <= 4; ++dy) {
            for (int dx = -4; dx <= 4; ++dx) {
                if (dy * dy + dx * dx > 20) continue;
                ASSERT_EQ(b.grid.at({cell->x + dx, cell->y + dy}), domain::CellState::kFree)
                    << "(" << p->x_m << ", " << p->y_m << ") is near a wall";
            }
        }
        in_room += b.building.rooms[0].contains(*p) ? 1 : 0;
    }
    EXPECT_NEAR(in_room / 2000.0, 0.7, 0.05);
}

TEST(FreePointSampler, OnlyPointsReachableFromAStation) {
    // The small building with the door gap walled up: the room is free but closed off.
    auto b = small_building(true);
    b.building.stations.push_back({1, "Station", {8.0, 5.0}});  // in the corridor
    FreePointSampler closed(b, 0.5);
    EXPECT_EQ(closed.room_cell_count(), 0U) << "the room cannot be reached";
    EXPECT_GT(closed.corridor_cell_count(), 0U);
    std::mt19937_64 rng(5);
    for (int i = 0; i < 200; ++i) {
        const auto p = closed.sample(rng, 0.7);
        ASSERT_TRUE(p.has_value());
        EXPECT_FALSE(b.building.rooms[0].contains(*p)) << "falls back to the corridor";
    }
    // With the door open again the room is reachable through the 1 m gap.
    const auto open = small_building();
    auto with_station = open;
    with_station.building.stations.push_back({1, "Station", {8.0, 5.0}});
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
            for (const auto& p : s.points) EXPECT_TRUE(is_clear(b, p, 0.45));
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
                    EXPECT_EQ(b.building.room_at(p).has_value(), fraction == 1.0) << p.x_m << ", " << p.y_m;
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
    const auto points = domain::corridor_points(b, 4, 0.5, 1.5);
    ASSERT_EQ(points.size(), 4U);
    for (std::size_t i = 0; i < points.size(); ++i) {
        EXPECT_FALSE(b.building.room_at(points[i]).has_value());
        EXPECT_TRUE(is_clear(b, points[i], 0.5));
        for (std::size_t j = 0; j < i; ++j) EXPECT_GE(domain::distance_m(points[i], points[j]), 1.5);
    }
}

}  // namespace
}  // namespace roomwise::sim
