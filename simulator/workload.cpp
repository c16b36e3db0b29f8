#include "simulator/workload.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "domain/clearance_map.hpp"
#include "domain/time.hpp"

namespace roomwise::sim {

namespace {

/// Cells reachable from a charging station through cells `pass_clearance_m` from walls
/// (4-connected); empty when the building has no station.
std::vector<bool> reachable_cells(const domain::BuildingMap& map,
                                  const domain::ClearanceMap& clearance, double pass_clearance_m) {
    const auto& g = map.grid;
    std::vector<bool> seen;
    if (map.building.stations.empty()) return seen;
    seen.assign(static_cast<std::size_t>(g.width()) * static_cast<std::size_t>(g.height()), false);
    const auto index = [&](domain::CellIndex c) {
        return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(g.width()) +
               static_cast<std::size_t>(c.x);
    };
    const auto passable = [&](domain::CellIndex c) {
        return g.contains(c) && g.at(c) == domain::CellState::kFree &&
               clearance.clearance_m(c) >= pass_clearance_m;
    };
    std::deque<domain::CellIndex> queue;
    // Start from the passable cells within 1 m of each station (a station may stand by a wall).
    const int reach = static_cast<int>(std::ceil(1.0 / g.resolution_m()));
    for (const auto& s : map.building.stations) {
        const auto centre = g.cell_of(s.position);
        if (!centre) continue;
        for (int dy = -reach; dy <= reach; ++dy) {
            for (int dx = -reach; dx <= reach; ++dx) {
                const domain::CellIndex c{centre->x + dx, centre->y + dy};
                if (dy * dy + dx * dx > reach * reach || !passable(c) || seen[index(c)]) continue;
                seen[index(c)] = true;
                queue.push_back(c);
            }
        }
    }
    while (!queue.empty()) {
        const auto c = queue.front();
        queue.pop_front();
        for (const auto& n : {domain::CellIndex{c.x + 1, c.y}, domain::CellIndex{c.x - 1, c.y},
                              domain::CellIndex{c.x, c.y + 1}, domain::CellIndex{c.x, c.y - 1}}) {
            if (!passable(n) || seen[index(n)]) continue;
            seen[index(n)] = true;
            queue.push_back(n);
        }
    }
    return seen;
}

}  // namespace

FreePointSampler::FreePointSampler(const domain::BuildingMap& map, double clearance_m,
                                   double pass_clearance_m)
    : map_(map), clearance_m_(clearance_m) {
    const auto& g = map.grid;
    const auto& rooms = map.building.rooms;
    const domain::ClearanceMap clearance(g);
    const auto reachable = reachable_cells(map, clearance, std::min(pass_clearance_m, clearance_m));
    std::vector<std::vector<domain::CellIndex>> by_room(rooms.size());
    // From the top row (max y) down: the order of the cells decides which one a draw picks.
    for (int y = g.height() - 1; y >= 0; --y) {
        for (int x = 0; x < g.width(); ++x) {
            const domain::CellIndex cell{x, y};
            if (g.at(cell) != domain::CellState::kFree || clearance.clearance_m(cell) < clearance_m) {
                continue;
            }
            if (!reachable.empty() &&
                !reachable[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width()) +
                           static_cast<std::size_t>(x)]) {
                continue;
            }
            const auto p = g.center_of(cell);
            bool in_room = false;
            for (std::size_t i = 0; i < rooms.size(); ++i) {
                if (rooms[i].contains(p)) {
                    by_room[i].push_back(cell);
                    in_room = true;
                    break;
                }
            }
            if (!in_room) corridor_.push_back(cell);
        }
    }
    for (auto& cells : by_room) {
        if (!cells.empty()) rooms_.push_back(std::move(cells));
    }
}

std::size_t FreePointSampler::room_cell_count() const {
    std::size_t n = 0;
    for (const auto& r : rooms_) n += r.size();
    return n;
}

domain::Point2 FreePointSampler::jitter(domain::CellIndex c, std::mt19937_64& /*rng*/) const {
    // The cell centre: its clearance was measured there.
    return map_.grid.center_of(c);
}

std::optional<domain::Point2> FreePointSampler::sample(std::mt19937_64& rng, double room_fraction) const {
    const bool want_room = std::bernoulli_distribution(room_fraction)(rng);
    const bool use_room = want_room ? !rooms_.empty() : corridor_.empty();
    if (use_room && !rooms_.empty()) {
        const auto& room = rooms_[std::uniform_int_distribution<std::size_t>(0, rooms_.size() - 1)(rng)];
        return jitter(room[std::uniform_int_distribution<std::size_t>(0, room.size() - 1)(rng)], rng);
    }
    if (!corridor_.empty()) {
        return jitter(corridor_[std::uniform_int_distribution<std::size_t>(0, corridor_.size() - 1)(rng)], rng);
    }
    return std::nullopt;
}

WorkloadGenerator::WorkloadGenerator(WorkloadConfig config, const domain::BuildingMap& map)
    : config_(config), sampler_(map, config.clearance_m), rng_(config.seed),
      deadline_rng_(config.seed ^ 0x9e3779b97f4a7c15ULL) {}

Submission WorkloadGenerator::make(domain::Timestamp arrival) {
    Submission s;
    if (config_.deadline_fraction > 0.0 &&
        std::bernoulli_distribution(std::min(1.0, config_.deadline_fraction))(deadline_rng_)) {
        s.deadline = domain::add(arrival, domain::Seconds{config_.deadline_min * 60.0});
    }
    s.priority = std::uniform_int_distribution<int>(2, 4)(rng_);
    int n = 1;
    if (std::bernoulli_distribution(config_.chain_fraction)(rng_)) {
        n = std::uniform_int_distribution<int>(config_.chain_min, std::max(config_.chain_min, config_.chain_max))(rng_);
    }
    for (int i = 0; i < n; ++i) {
        if (auto p = sampler_.sample(rng_, config_.room_fraction)) s.points.push_back(*p);
    }
    return s;
}

std::vector<Submission> WorkloadGenerator::due(domain::Timestamp now) {
    std::vector<Submission> out;
    if (config_.tasks_per_hour <= 0.0) return out;
    std::exponential_distribution<double> gap(config_.tasks_per_hour / 3600.0);
    if (!next_) {
        next_ = domain::add(config_.start.value_or(now), domain::Seconds{gap(rng_)});
        if (!config_.start) return out;
    }
    // Bounded per call so a clock jump does not flood the server. Counted from a fixed start
    // (the evaluation) the rest comes with the next calls, so every run gets every arrival;
    // otherwise the process restarts from `now`.
    while (*next_ <= now && out.size() < kMaxPerCall) {
        out.push_back(make(*next_));
        next_ = domain::add(*next_, domain::Seconds{gap(rng_)});
    }
    if (*next_ <= now && !config_.start) next_ = domain::add(now, domain::Seconds{gap(rng_)});
    std::erase_if(out, [](const Submission& s) { return s.points.empty(); });
    return out;
}

}  // namespace roomwise::sim
