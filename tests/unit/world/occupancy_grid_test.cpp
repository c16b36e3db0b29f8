#include "domain/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include "world/collision_grid.hpp"

namespace roomwise::world {
namespace {

using domain::CellIndex;
using domain::CellState;
using domain::OccupancyGrid;

// 10 x 10 cells of 0.1 m with origin (1, 2); a single occupied cell at (5, 5).
OccupancyGrid small_grid() {
    std::vector<CellState> cells(100, CellState::kFree);
    cells[5 * 10 + 5] = CellState::kOccupied;
    return OccupancyGrid(10, 10, 0.1, {1.0, 2.0}, cells);
}

TEST(OccupancyGrid, CellLookupHonoursOriginAndBounds) {
    const auto g = small_grid();
    EXPECT_EQ(g.cell_of({1.0, 2.0}), (CellIndex{0, 0}));
    EXPECT_EQ(g.cell_of({1.55, 2.55}), (CellIndex{5, 5}));
    EXPECT_FALSE(g.cell_of({0.99, 2.5}).has_value());
    EXPECT_FALSE(g.cell_of({2.0, 2.5}).has_value());  // max edge is off the map
    EXPECT_EQ(g.state_at({1.55, 2.55}), CellState::kOccupied);
    EXPECT_EQ(g.state_at({1.05, 2.05}), CellState::kFree);
    EXPECT_FALSE(g.state_at({5.0, 5.0}).has_value());
}

TEST(CollisionGrid, InflatesByRobotRadius) {
    const auto c = CollisionGrid::inflate(small_grid(), 0.2);
    EXPECT_FALSE(c.is_free(CellIndex{5, 5}));
    EXPECT_FALSE(c.is_free(CellIndex{7, 5}));   // 0.2 m away: inside the radius
    EXPECT_FALSE(c.is_free(CellIndex{6, 6}));   // 0.14 m diagonal
    EXPECT_TRUE(c.is_free(CellIndex{8, 5}));    // 0.3 m away
    EXPECT_TRUE(c.is_free(CellIndex{7, 7}));    // 0.28 m diagonal
    EXPECT_FALSE(c.is_free(domain::Point2{0.5, 2.5}));  // off the map
}

TEST(CollisionGrid, SegmentCheckSeesThinObstacles) {
    const auto c = CollisionGrid::inflate(small_grid(), 0.0);
    EXPECT_FALSE(c.segment_free({1.05, 2.55}, {1.95, 2.55}));  // crosses the occupied cell
    EXPECT_TRUE(c.segment_free({1.05, 2.45}, {1.95, 2.45}));   // the row below is free
    EXPECT_TRUE(c.nearest_free({1.55, 2.55}, 0.2).has_value());
    EXPECT_FALSE(c.nearest_free({1.55, 2.55}, 0.05).has_value());
}

}  // namespace
}  // namespace roomwise::world

namespace roomwise::world {
namespace {

using domain::CellState;
using domain::OccupancyGrid;

// The strided exact check agrees with dense sampling: never "free" when a 2 mm sample is blocked.
TEST(CollisionGrid, SegmentCheckIsConservativeAgainstDenseSampling) {
    std::vector<CellState> cells(80 * 60, CellState::kFree);
    for (int y = 0; y < 60; ++y) {
        for (int x = 0; x < 80; ++x) {
            if ((x * 7 + y * 13) % 23 == 0 || x == 40) cells[static_cast<std::size_t>(y * 80 + x)] = CellState::kOccupied;
        }
    }
    const auto g = CollisionGrid::inflate(OccupancyGrid(80, 60, 0.1, {-1.0, 2.0}, cells), 0.05);
    unsigned seed = 12345;
    const auto next = [&seed] {
        seed = seed * 1103515245u + 12345u;
        return static_cast<double>((seed >> 8) & 0xffff) / 65536.0;
    };
    int free_count = 0;
    for (int i = 0; i < 2000; ++i) {
        const domain::Point2 a{-1.0 + 8.0 * next(), 2.0 + 6.0 * next()};
        const domain::Point2 b{a.x_m + (next() - 0.5) * 3.0, a.y_m + (next() - 0.5) * 3.0};
        if (!g.segment_free(a, b)) continue;
        ++free_count;
        const int n = static_cast<int>(domain::distance_m(a, b) / 0.002) + 1;
        for (int k = 0; k <= n; ++k) {
            const double s = static_cast<double>(k) / n;
            ASSERT_TRUE(g.is_free(domain::Point2{a.x_m + s * (b.x_m - a.x_m), a.y_m + s * (b.y_m - a.y_m)}))
                << "segment " << i;
        }
    }
    EXPECT_GT(free_count, 100);
}

}  // namespace
}  // namespace roomwise::world
