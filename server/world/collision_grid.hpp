#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "domain/geometry.hpp"
#include "domain/occupancy_grid.hpp"

namespace roomwise::world {

/// Where a disc-shaped robot's centre may be: the occupancy grid inflated by the robot radius.
/// A cell is free when it is free in the occupancy grid and no occupied or unknown cell's
/// centre lies within the radius of its centre. Off the map is never free.
class CollisionGrid {
public:
    CollisionGrid() = default;

    /// Inflates `grid` by `robot_radius_m` (>= 0).
    [[nodiscard]] static CollisionGrid inflate(const domain::OccupancyGrid& grid, double robot_radius_m);

    [[nodiscard]] const domain::OccupancyGrid& grid() const { return grid_; }
    [[nodiscard]] double robot_radius_m() const { return robot_radius_m_; }

    [[nodiscard]] bool is_free(domain::CellIndex c) const {
        return grid_.contains(c) && free_[static_cast<std::size_t>(c.y) * grid_.width() + c.x] != 0;
    }
    [[nodiscard]] bool is_free(domain::Point2 p) const {
        const auto c = grid_.cell_of(p);
        return c && is_free(*c);
    }
    /// Whether every cell the straight segment a-b touches is free (exact grid traversal).
    [[nodiscard]] bool segment_free(domain::Point2 a, domain::Point2 b) const;
    /// The free cell centre nearest to `p` within `max_distance_m`, or `p` itself when free.
    [[nodiscard]] std::optional<domain::Point2> nearest_free(domain::Point2 p,
                                                             double max_distance_m) const;

private:
    bool traverse_free(domain::Point2 a, domain::Point2 b) const;

    domain::OccupancyGrid grid_;  ///< the inflated grid: kOccupied where blocked
    std::vector<unsigned char> free_;
    /// Chebyshev distance in cells to the nearest blocked or off-map cell (0 when blocked): every
    /// cell within clearance - 1 of a cell is free, so segment checks can stride through open
    /// space.
    std::vector<std::uint16_t> clearance_;
    double robot_radius_m_ = 0.0;
};

}  // namespace roomwise::world
