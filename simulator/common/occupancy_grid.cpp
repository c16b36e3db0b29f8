#include "common/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"

namespace roomwise::common {

OccupancyGrid::OccupancyGrid(double origin_x_m, double origin_y_m, double resolution_m, int width,
                             int height, std::vector<int8_t> values)
    : origin_x_m_(origin_x_m),
      origin_y_m_(origin_y_m),
      resolution_m_(resolution_m),
      width_(width),
      height_(height),
      values_(std::move(values)) {
    compute_clearance();
}

absl::StatusOr<OccupancyGrid> OccupancyGrid::from_rle(double origin_x_m, double origin_y_m,
                                                      double resolution_m, int width, int height,
                                                      const std::vector<int32_t>& rle) {
    if (width <= 0 || height <= 0 || !(resolution_m > 0.0)) {
        return absl::InvalidArgumentError(absl::StrCat("bad grid geometry: width ", width,
                                                       ", height ", height, ", resolution ",
                                                       resolution_m));
    }
    if (rle.size() % 2 != 0) {
        return absl::InvalidArgumentError(
            absl::StrCat("occupancy_rle has an odd length ", rle.size()));
    }
    const auto cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<int8_t> values;
    values.reserve(cells);
    for (std::size_t i = 0; i < rle.size(); i += 2) {
        if (rle[i + 1] < 0 || values.size() + static_cast<std::size_t>(rle[i + 1]) > cells) {
            return absl::InvalidArgumentError(
                absl::StrCat("occupancy_rle run ", i / 2, " of ", rle[i + 1], " cells overflows ",
                             cells, " cells"));
        }
        values.insert(values.end(), static_cast<std::size_t>(rle[i + 1]),
                      static_cast<int8_t>(rle[i]));
    }
    if (values.size() != cells) {
        return absl::InvalidArgumentError(absl::StrCat("occupancy_rle decodes to ", values.size(),
                                                       " cells, expected ", cells));
    }
    return OccupancyGrid(origin_x_m, origin_y_m, resolution_m, width, height, std::move(values));
}

std::optional<Cell> OccupancyGrid::cell_of(domain::Point2 p) const {
    const double fx = (p.x_m - origin_x_m_) / resolution_m_;
    const double fy = (p.y_m - origin_y_m_) / resolution_m_;
    if (!(fx >= 0.0) || !(fy >= 0.0) || fx >= width_ || fy >= height_) return std::nullopt;
    const int col = static_cast<int>(fx);
    const int row = height_ - 1 - static_cast<int>(fy);
    return Cell{col, row};
}

domain::Point2 OccupancyGrid::centre_of(Cell c) const {
    return {origin_x_m_ + (c.col + 0.5) * resolution_m_,
            origin_y_m_ + (height_ - 1 - c.row + 0.5) * resolution_m_};
}

bool OccupancyGrid::is_free(domain::Point2 p, double clearance_m) const {
    const auto c = cell_of(p);
    return c && values_[index(*c)] == 0 && clearance_m_[index(*c)] + 1e-6 >= clearance_m;
}

void OccupancyGrid::compute_clearance() {
    // Two-pass 3-4 chamfer distance transform: within ~8% of Euclidean, plenty for keeping
    // sampled points half a metre off the walls. The border counts as an obstacle.
    const int w = width_;
    const int h = height_;
    constexpr float kInf = std::numeric_limits<float>::max() / 4;
    std::vector<float> d(values_.size(), kInf);
    for (std::size_t i = 0; i < values_.size(); ++i) {
        if (values_[i] != 0) d[i] = 0.0F;
    }
    auto at = [&](int c, int r) -> float {
        if (c < 0 || r < 0 || c >= w || r >= h) return 0.0F;
        return d[static_cast<std::size_t>(r) * static_cast<std::size_t>(w) + static_cast<std::size_t>(c)];
    };
    for (int r = 0; r < h; ++r) {
        for (int c = 0; c < w; ++c) {
            float& v = d[static_cast<std::size_t>(r) * static_cast<std::size_t>(w) + static_cast<std::size_t>(c)];
            v = std::min({v, at(c - 1, r) + 3, at(c, r - 1) + 3, at(c - 1, r - 1) + 4, at(c + 1, r - 1) + 4});
        }
    }
    for (int r = h - 1; r >= 0; --r) {
        for (int c = w - 1; c >= 0; --c) {
            float& v = d[static_cast<std::size_t>(r) * static_cast<std::size_t>(w) + static_cast<std::size_t>(c)];
            v = std::min({v, at(c + 1, r) + 3, at(c, r + 1) + 3, at(c + 1, r + 1) + 4, at(c - 1, r + 1) + 4});
        }
    }
    clearance_m_.resize(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
        // A free cell next to a wall is 3 units away centre-to-centre but only half a cell from
        // the wall's edge.
        clearance_m_[i] = d[i] == 0.0F ? 0.0F
                                       : static_cast<float>((d[i] / 3.0F - 0.5F) * resolution_m_);
    }
}

}  // namespace roomwise::common
