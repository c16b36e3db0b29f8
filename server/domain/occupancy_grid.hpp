#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "domain/geometry.hpp"

namespace roomwise::domain {

/// Trinary cell state of a ROS map_server map (docs/building-format.md).
enum class CellState : std::uint8_t { kFree, kOccupied, kUnknown };

/// A cell: `x` counts columns from the map's min x, `y` rows from its min y (not image rows).
struct CellIndex {
    int x = 0;
    int y = 0;

    friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

/// A building's occupancy grid in the map frame. Cell (0, 0) is the one at `origin` (the lower
/// left corner of the map); cells are squares of `resolution_m`. The one grid of every process:
/// the server loads it from the PGM (world::load_occupancy_grid), agent and simulator get it
/// from GetBuilding (common::from_proto); both images send row 0 at the top and flip it there.
class OccupancyGrid {
public:
    OccupancyGrid() = default;
    /// `cells` is row-major from the bottom row (min y) up; size must be width * height.
    OccupancyGrid(int width, int height, double resolution_m, Point2 origin,
                  std::vector<CellState> cells);

    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }
    [[nodiscard]] double resolution_m() const { return resolution_m_; }
    /// Lower left corner of the map, metres.
    [[nodiscard]] Point2 origin() const { return origin_; }
    /// Upper right corner of the map, metres.
    [[nodiscard]] Point2 max_corner() const {
        return {origin_.x_m + width_ * resolution_m_, origin_.y_m + height_ * resolution_m_};
    }

    /// Whether `p` lies on the map (half-open: the max edges belong to no cell).
    [[nodiscard]] bool contains(Point2 p) const;
    [[nodiscard]] bool contains(CellIndex c) const {
        return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
    }
    /// The cell holding `p`, nullopt off the map.
    [[nodiscard]] std::optional<CellIndex> cell_of(Point2 p) const;
    /// Centre of a cell, metres.
    [[nodiscard]] Point2 center_of(CellIndex c) const {
        return {origin_.x_m + (c.x + 0.5) * resolution_m_, origin_.y_m + (c.y + 0.5) * resolution_m_};
    }
    /// State of a cell. Precondition: contains(c).
    [[nodiscard]] CellState at(CellIndex c) const {
        return cells_[static_cast<std::size_t>(c.y) * width_ + c.x];
    }
    /// State at a point; nullopt off the map.
    [[nodiscard]] std::optional<CellState> state_at(Point2 p) const;

private:
    int width_ = 0;
    int height_ = 0;
    double resolution_m_ = 0.05;
    Point2 origin_;
    std::vector<CellState> cells_;
};

}  // namespace roomwise::domain
