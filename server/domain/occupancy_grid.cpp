#include "domain/occupancy_grid.hpp"

#include <cassert>
#include <cmath>
#include <utility>

namespace roomwise::domain {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution_m, Point2 origin,
                             std::vector<CellState> cells)
    : width_(width),
      height_(height),
      resolution_m_(resolution_m),
      origin_(origin),
      cells_(std::move(cells)) {
    assert(width_ >= 0 && height_ >= 0 && resolution_m_ > 0.0);
    assert(cells_.size() == static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
}

bool OccupancyGrid::contains(Point2 p) const { return cell_of(p).has_value(); }

std::optional<CellIndex> OccupancyGrid::cell_of(Point2 p) const {
    if (!is_finite(p)) return std::nullopt;
    const double fx = std::floor((p.x_m - origin_.x_m) / resolution_m_);
    const double fy = std::floor((p.y_m - origin_.y_m) / resolution_m_);
    if (fx < 0.0 || fy < 0.0 || fx >= width_ || fy >= height_) return std::nullopt;
    return CellIndex{static_cast<int>(fx), static_cast<int>(fy)};
}

std::optional<CellState> OccupancyGrid::state_at(Point2 p) const {
    const auto c = cell_of(p);
    if (!c) return std::nullopt;
    return at(*c);
}

}  // namespace roomwise::domain
