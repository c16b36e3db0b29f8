#include "world/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include "world/collision_grid.hpp"

namespace roomwise::world {
namespace {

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
