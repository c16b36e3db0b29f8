#include "world/collision_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace roomwise::world {

CollisionGrid CollisionGrid::inflate(const domain::OccupancyGrid& grid, double robot_radius_m) {
    CollisionGrid out;
    out.robot_radius_m_ = std::max(0.0, robot_radius_m);
    const int w = grid.width();
    const int h = grid.height();
    const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    out.free_.assign(n, 1);
    const auto blocked = [&](int x, int y) { return grid.at({x, y}) != domain::CellState::kFree; };
    // Disc of cell offsets whose centres are within the radius.
    const double r_cells = out.robot_radius_m_ / grid.resolution_m();
    const int r = static_cast<int>(std::floor(r_cells));
    std::vector<domain::CellIndex> disc;
    for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
            if (dx * dx + dy * dy <= r_cells * r_cells + 1e-9) disc.push_back({dx, dy});
        }
    }
    // Only blocked cells with a free 4-neighbour can reach free space: stamping those alone is
    // enough and keeps inflation linear in the length of the walls, not their area.
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            if (!blocked(x, y)) continue;
            out.free_[static_cast<std::size_t>(y) * w + x] = 0;
            const bool boundary = (x > 0 && !blocked(x - 1, y)) || (x + 1 < w && !blocked(x + 1, y)) ||
                                  (y > 0 && !blocked(x, y - 1)) || (y + 1 < h && !blocked(x, y + 1));
            if (!boundary) continue;
            for (const auto& d : disc) {
                const int cx = x + d.x;
                const int cy = y + d.y;
                if (cx >= 0 && cy >= 0 && cx < w && cy < h) {
                    out.free_[static_cast<std::size_t>(cy) * w + cx] = 0;
                }
            }
        }
    }
    // Two-pass chamfer transform with unit weights: Chebyshev distance to the nearest blocked
    // cell, with the outside of the map counting as blocked.
    out.clearance_.assign(n, 0);
    const auto idx = [w](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
    const auto edge = [&](int x, int y) {
        return static_cast<std::uint16_t>(std::min({x + 1, y + 1, w - x, h - y, 65535}));
    };
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            if (out.free_[idx(x, y)] == 0) continue;
            std::uint16_t d = edge(x, y);
            if (x > 0) d = std::min<std::uint16_t>(d, out.clearance_[idx(x - 1, y)] + 1);
            if (y > 0) {
                d = std::min<std::uint16_t>(d, out.clearance_[idx(x, y - 1)] + 1);
                if (x > 0) d = std::min<std::uint16_t>(d, out.clearance_[idx(x - 1, y - 1)] + 1);
                if (x + 1 < w) d = std::min<std::uint16_t>(d, out.clearance_[idx(x + 1, y - 1)] + 1);
            }
            out.clearance_[idx(x, y)] = d;
        }
    }
    for (int y = h - 1; y >= 0; --y) {
        for (int x = w - 1; x >= 0; --x) {
            if (out.free_[idx(x, y)] == 0) continue;
            std::uint16_t d = out.clearance_[idx(x, y)];
            if (x + 1 < w) d = std::min<std::uint16_t>(d, out.clearance_[idx(x + 1, y)] + 1);
            if (y + 1 < h) {
                d = std::min<std::uint16_t>(d, out.clearance_[idx(x, y + 1)] + 1);
                if (x + 1 < w) d = std::min<std::uint16_t>(d, out.clearance_[idx(x + 1, y + 1)] + 1);
                if (x > 0) d = std::min<std::uint16_t>(d, out.clearance_[idx(x - 1, y + 1)] + 1);
            }
            out.clearance_[idx(x, y)] = d;
        }
    }
    std::vector<domain::CellState> cells(n);
    for (std::size_t i = 0; i < n; ++i) {
        cells[i] = out.free_[i] != 0 ? domain::CellState::kFree : domain::CellState::kOccupied;
    }
    out.grid_ = domain::OccupancyGrid(w, h, grid.resolution_m(), grid.origin(), std::move(cells));
    return out;
}

bool CollisionGrid::segment_free(domain::Point2 a, domain::Point2 b) const {
    // Stride through open space: from a point in a cell with clearance k, the next (k - 1) cells'
    // worth of segment only touches cells within Chebyshev distance k - 1, all free. Near
    // obstacles fall back to the exact traversal, a few cells at a time. Works in cell units.
    const double inv = 1.0 / grid_.resolution_m();
    const double ax = (a.x_m - grid_.origin().x_m) * inv;
    const double ay = (a.y_m - grid_.origin().y_m) * inv;
    const double dx = (b.x_m - a.x_m) * inv;
    const double dy = (b.y_m - a.y_m) * inv;
    const double len = std::sqrt(dx * dx + dy * dy);
    if (!std::isfinite(len)) return false;
    const double ux = len > 0 ? dx / len : 0.0;
    const double uy = len > 0 ? dy / len : 0.0;
    const int w = grid_.width();
    const int h = grid_.height();
    const auto at = [&](double t) {
        return domain::Point2{a.x_m + ux * t / inv, a.y_m + uy * t / inv};
    };
    double t = 0.0;
    while (true) {
        const double px = ax + ux * t;
        const double py = ay + uy * t;
        if (!(px >= 0.0 && py >= 0.0 && px < w && py < h)) return false;
        const std::size_t i =
            static_cast<std::size_t>(static_cast<int>(py)) * w + static_cast<std::size_t>(static_cast<int>(px));
        const int k = clearance_[i];  // 0 when blocked
        if (k == 0) return false;
        if (k >= 2) {
            t += k - 1;
            if (t >= len) return is_free(b);
            continue;
        }
        constexpr double kExactPieceCells = 8.0;
        const double t_next = std::min(len, t + kExactPieceCells);
        if (!traverse_free(at(t), t_next >= len ? b : at(t_next))) return false;
        if (t_next >= len) return true;
        t = t_next;
    }
}

bool CollisionGrid::traverse_free(domain::Point2 a, domain::Point2 b) const {
    // Exact supercover traversal (Amanatides & Woo): every cell the segment touches is checked,
    // so no corner can be clipped between two samples. Where the segment passes exactly through
    // a cell corner both side cells are checked too (conservative).
    if (!is_free(a) || !is_free(b)) return false;
    const double res = grid_.resolution_m();
    const double ax = (a.x_m - grid_.origin().x_m) / res;
    const double ay = (a.y_m - grid_.origin().y_m) / res;
    const double bx = (b.x_m - grid_.origin().x_m) / res;
    const double by = (b.y_m - grid_.origin().y_m) / res;
    int x = static_cast<int>(std::floor(ax));
    int y = static_cast<int>(std::floor(ay));
    const int x_end = static_cast<int>(std::floor(bx));
    const int y_end = static_cast<int>(std::floor(by));
    const double dx = bx - ax;
    const double dy = by - ay;
    const int step_x = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
    const int step_y = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double t_delta_x = step_x != 0 ? std::abs(1.0 / dx) : kInf;
    const double t_delta_y = step_y != 0 ? std::abs(1.0 / dy) : kInf;
    double t_max_x = step_x > 0 ? (std::floor(ax) + 1.0 - ax) * t_delta_x
                     : step_x < 0 ? (ax - std::floor(ax)) * t_delta_x
                                  : kInf;
    double t_max_y = step_y > 0 ? (std::floor(ay) + 1.0 - ay) * t_delta_y
                     : step_y < 0 ? (ay - std::floor(ay)) * t_delta_y
                                  : kInf;
    const int max_steps = std::abs(x_end - x) + std::abs(y_end - y) + 2;
    for (int i = 0; i <= max_steps; ++i) {
        if (!is_free(domain::CellIndex{x, y})) return false;
        if (x == x_end && y == y_end) return true;
        // Past the end of the segment: rounding put the end in a neighbouring cell, both free.
        if (std::min(t_max_x, t_max_y) > 1.0) return true;
        constexpr double kEps = 1e-12;
        if (std::abs(t_max_x - t_max_y) < kEps) {
            if (!is_free(domain::CellIndex{x + step_x, y}) || !is_free(domain::CellIndex{x, y + step_y})) return false;
            x += step_x;
            y += step_y;
            t_max_x += t_delta_x;
            t_max_y += t_delta_y;
        } else if (t_max_x < t_max_y) {
            x += step_x;
            t_max_x += t_delta_x;
        } else {
            y += step_y;
            t_max_y += t_delta_y;
        }
    }
    return true;
}

std::optional<domain::Point2> CollisionGrid::nearest_free(domain::Point2 p,
                                                          double max_distance_m) const {
    if (is_free(p)) return p;
    if (!domain::is_finite(p)) return std::nullopt;
    const double res = grid_.resolution_m();
    const int r = static_cast<int>(std::ceil(max_distance_m / res));
    const int cx = static_cast<int>(std::floor((p.x_m - grid_.origin().x_m) / res));
    const int cy = static_cast<int>(std::floor((p.y_m - grid_.origin().y_m) / res));
    double best = std::numeric_limits<double>::infinity();
    std::optional<domain::Point2> out;
    for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
            const domain::CellIndex c{cx + dx, cy + dy};
            if (!is_free(c)) continue;
            const auto q = grid_.center_of(c);
            const double d = domain::distance_m(p, q);
            if (d <= max_distance_m && d < best) {
                best = d;
                out = q;
            }
        }
    }
    return out;
}

}  // namespace roomwise::world
