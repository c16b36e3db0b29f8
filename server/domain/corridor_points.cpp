#include "domain/corridor_points.hpp"

#include <algorithm>

#include "domain/clearance_map.hpp"

namespace roomwise::domain {

std::vector<Point2> corridor_points(const BuildingMap& map, std::size_t count, double clearance_m,
                                    double spacing_m) {
    // Collect the corridor cells with the most clearance first (the corridor's centre line),
    // then greedily keep those spaced apart. Cells are visited from the top row (max y) down,
    // which decides among equally good ones.
    struct Candidate {
        Point2 p;
        double clearance;
    };
    std::vector<Candidate> candidates;
    const auto& g = map.grid;
    const ClearanceMap clearance(g);
    const int step = std::max(1, static_cast<int>(0.25 / g.resolution_m()));
    for (int r = 0; r < g.height(); r += step) {
        const int y = g.height() - 1 - r;
        for (int x = 0; x < g.width(); x += step) {
            const CellIndex cell{x, y};
            if (g.at(cell) != CellState::kFree || clearance.clearance_m(cell) < clearance_m) continue;
            const Point2 p = g.center_of(cell);
            if (map.building.room_at(p).has_value()) continue;
            bool near_station = false;
            for (const auto& s : map.building.stations) near_station |= distance_m(s.position, p) < 1.0;
            if (near_station) continue;
            candidates.push_back({p, clearance.clearance_m(cell)});
        }
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
        if (a.clearance != b.clearance) return a.clearance > b.clearance;
        return a.p.x_m < b.p.x_m;
    });
    std::vector<Point2> out;
    for (const auto& cand : candidates) {
        if (out.size() >= count) break;
        const bool far = std::all_of(out.begin(), out.end(), [&](Point2 q) {
            return distance_m(q, cand.p) >= spacing_m;
        });
        if (far) out.push_back(cand.p);
    }
    std::sort(out.begin(), out.end(), [](Point2 a, Point2 c) {
        return a.x_m != c.x_m ? a.x_m < c.x_m : a.y_m < c.y_m;
    });
    return out;
}

}  // namespace roomwise::domain
