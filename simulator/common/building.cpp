#include "common/building.hpp"

#include <algorithm>

namespace roomwise::common {

std::vector<domain::Point2> corridor_points(const Building& b, std::size_t count, double clearance_m,
                                   double spacing_m) {
    // Collect the corridor cells with the most clearance first (the corridor's centre line),
    // then greedily keep those spaced apart.
    struct Candidate {
        domain::Point2 p;
        double clearance;
    };
    std::vector<Candidate> candidates;
    const auto& g = b.grid;
    const int step = std::max(1, static_cast<int>(0.25 / g.resolution_m()));
    for (int r = 0; r < g.height(); r += step) {
        for (int c = 0; c < g.width(); c += step) {
            const Cell cell{c, r};
            if (g.value(cell) != 0 || g.clearance_m(cell) < clearance_m) continue;
            const domain::Point2 p = g.centre_of(cell);
            if (b.room_at(p) != nullptr) continue;
            bool near_station = false;
            for (const auto& s : b.stations) near_station |= domain::distance_m(s.position, p) < 1.0;
            if (near_station) continue;
            candidates.push_back({p, g.clearance_m(cell)});
        }
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b2) {
        if (a.clearance != b2.clearance) return a.clearance > b2.clearance;
        return a.p.x_m < b2.p.x_m;
    });
    std::vector<domain::Point2> out;
    for (const auto& cand : candidates) {
        if (out.size() >= count) break;
        const bool far = std::all_of(out.begin(), out.end(), [&](domain::Point2 q) {
            return domain::distance_m(q, cand.p) >= spacing_m;
        });
        if (far) out.push_back(cand.p);
    }
    std::sort(out.begin(), out.end(), [](domain::Point2 a, domain::Point2 c) {
        return a.x_m != c.x_m ? a.x_m < c.x_m : a.y_m < c.y_m;
    });
    return out;
}

}  // namespace roomwise::common
