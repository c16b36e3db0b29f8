#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "domain/geometry.hpp"

namespace roomwise::common {

/// A cell index: column (x) and row, row 0 at the top (max y), as the Building message sends it.
struct Cell {
    int col = 0;
    int row = 0;
    friend bool operator==(const Cell&, const Cell&) = default;
};

/// The building's occupancy grid (0 free, 100 occupied, -1 unknown) with a clearance map.
class OccupancyGrid {
public:
    /// `values` row-major, row 0 at the top. Precondition: values.size() == width * height.
    OccupancyGrid(double origin_x_m, double origin_y_m, double resolution_m, int width, int height,
                  std::vector<int8_t> values);

    /// Decode the run-length pairs (value, count) of Building.occupancy_rle.
    [[nodiscard]] static absl::StatusOr<OccupancyGrid> from_rle(double origin_x_m, double origin_y_m,
                                                                double resolution_m, int width,
                                                                int height,
                                                                const std::vector<int32_t>& rle);

    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }
    [[nodiscard]] double resolution_m() const { return resolution_m_; }

    /// The cell containing `p`, or nullopt outside the map.
    [[nodiscard]] std::optional<Cell> cell_of(domain::Point2 p) const;
    /// Centre of `c`.
    [[nodiscard]] domain::Point2 centre_of(Cell c) const;
    /// The raw value of `c` (precondition: inside the map).
    [[nodiscard]] int8_t value(Cell c) const { return values_[index(c)]; }
    /// True if `p` is in a free cell whose distance to any occupied or unknown cell (or the map
    /// border) is at least `clearance_m`.
    [[nodiscard]] bool is_free(domain::Point2 p, double clearance_m) const;
    /// Distance from the centre of `c` to the nearest non-free cell, metres (chamfer estimate).
    [[nodiscard]] double clearance_m(Cell c) const { return clearance_m_[index(c)]; }

private:
    [[nodiscard]] std::size_t index(Cell c) const {
        return static_cast<std::size_t>(c.row) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(c.col);
    }
    void compute_clearance();

    double origin_x_m_;
    double origin_y_m_;
    double resolution_m_;
    int width_;
    int height_;
    std::vector<int8_t> values_;
    std::vector<float> clearance_m_;
};

}  // namespace roomwise::common
