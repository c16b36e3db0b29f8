#include "domain/clearance_map.hpp"

#include <algorithm>
#include <limits>

namespace roomwise::domain {

ClearanceMap::ClearanceMap(const OccupancyGrid& grid)
    : width_(grid.width()), height_(grid.height()) {
    // Two-pass 3-4 chamfer distance transform; the border counts as an obstacle. The first pass
    // runs from the top row (max y) down, the second from the bottom up: the order the agent's
    // grid had when row 0 was the image's top, so every value stays the same float.
    const int w = width_;
    const int h = height_;
    const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    constexpr float kInf = std::numeric_limits<float>::max() / 4;
    std::vector<float> d(n, kInf);
    const auto at_index = [w](int x, int y) {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
    };
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            if (grid.at({x, y}) != CellState::kFree) d[at_index(x, y)] = 0.0F;
        }
    }
    auto at = [&](int x, int y) -> float {
        if (x < 0 || y < 0 || x >= w || y >= h) return 0.0F;
        return d[at_index(x, y)];
    };
    for (int y = h - 1; y >= 0; --y) {
        for (int x = 0; x < w; ++x) {
            float& v = d[at_index(x, y)];
            v = std::min({v, at(x - 1, y) + 3, at(x, y + 1) + 3, at(x - 1, y + 1) + 4, at(x + 1, y + 1) + 4});
        }
    }
    for (int y = 0; y < h; ++y) {
        for (int x = w - 1; x >= 0; --x) {
            float& v = d[at_index(x, y)];
            v = std::min({v, at(x + 1, y) + 3, at(x, y - 1) + 3, at(x + 1, y - 1) + 4, at(x - 1, y - 1) + 4});
        }
    }
    const auto resolution_m = grid.resolution_m();
    clearance_m_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        // A free cell next to a wall is 3 units away centre-to-centre but only half a cell from
        // the wall's edge.
        clearance_m_[i] = d[i] == 0.0F ? 0.0F
                                       : static_cast<float>((d[i] / 3.0F - 0.5F) * resolution_m);
    }
}

bool ClearanceMap::is_clear(CellIndex c, double clearance_m) const {
    if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return false;
    const float v = clearance_m_[index(c)];
    return v > 0.0F && v + 1e-6 >= clearance_m;
}

}  // namespace roomwise::domain
