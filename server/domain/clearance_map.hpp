#pragma once

#include <cstddef>
#include <vector>

#include "domain/occupancy_grid.hpp"

namespace roomwise::domain {

/// How far each cell of an occupancy grid is from the nearest cell that is not free (occupied
/// or unknown) or the map border: a 3-4 chamfer distance transform, within ~8 % of Euclidean,
/// plenty for keeping sampled points and start poses half a metre off the walls. Agent and
/// simulator use it (default start poses, the workload's free points); the planner inflates the
/// grid exactly instead (world::CollisionGrid).
class ClearanceMap {
public:
    ClearanceMap() = default;
    explicit ClearanceMap(const OccupancyGrid& grid);

    /// Distance from the centre of `c` to the edge of the nearest non-free cell, metres: 0
    /// exactly for a non-free cell, at least half a cell for a free one. Precondition: `c` is
    /// on the grid.
    [[nodiscard]] double clearance_m(CellIndex c) const { return clearance_m_[index(c)]; }
    /// Whether `c` is on the grid, free, and at least `clearance_m` (> 0) from any non-free cell.
    [[nodiscard]] bool is_clear(CellIndex c, double clearance_m) const;

private:
    [[nodiscard]] std::size_t index(CellIndex c) const {
        return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(c.x);
    }

    int width_ = 0;
    int height_ = 0;
    std::vector<float> clearance_m_;
};

}  // namespace roomwise::domain
