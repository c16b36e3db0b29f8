#include "domain/clearance_map.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "domain/occupancy_grid.hpp"

namespace roomwise::domain {
namespace {

// 7 x 7 cells of 1 m, free but for (3, 5), two rows below the top.
OccupancyGrid grid_with_one_wall_cell() {
    std::vector<CellState> cells(49, CellState::kFree);
    cells[5 * 7 + 3] = CellState::kOccupied;
    return OccupancyGrid(7, 7, 1.0, {0.0, 0.0}, cells);
}

TEST(ClearanceMap, ChamferDistanceToTheNearestNonFreeCellOrTheBorder) {
    const ClearanceMap c(grid_with_one_wall_cell());
    EXPECT_DOUBLE_EQ(c.clearance_m({3, 5}), 0.0) << "a wall cell";
    EXPECT_DOUBLE_EQ(c.clearance_m({3, 4}), 0.5) << "next to the wall: half a cell";
    EXPECT_DOUBLE_EQ(c.clearance_m({0, 0}), 0.5) << "the border counts as a wall";
    // Three rows below the wall and three above the bottom border: 9 chamfer units.
    EXPECT_DOUBLE_EQ(c.clearance_m({3, 2}), 2.5);
    // Diagonal to the wall cell: 4 units.
    EXPECT_NEAR(c.clearance_m({4, 4}), (4.0 / 3.0 - 0.5), 1e-6);
}

TEST(ClearanceMap, IsClearNeedsAFreeCellOnTheMapFarEnoughFromWalls) {
    const ClearanceMap c(grid_with_one_wall_cell());
    EXPECT_TRUE(c.is_clear({3, 2}, 2.5));
    EXPECT_FALSE(c.is_clear({3, 2}, 2.6));
    EXPECT_TRUE(c.is_clear({3, 4}, 0.5));
    EXPECT_FALSE(c.is_clear({3, 5}, 0.0)) << "a wall cell is never clear";
    EXPECT_FALSE(c.is_clear({7, 0}, 0.1)) << "off the map";
    EXPECT_FALSE(c.is_clear({0, -1}, 0.1)) << "off the map";
}

}  // namespace
}  // namespace roomwise::domain
