#include "simulator/workload.hpp"

namespace roomwise::sim {

FreePointSampler::FreePointSampler(const common::Building& building, double clearance_m)
    : building_(building), clearance_m_(clearance_m) {
    const auto& g = building.grid;
    std::vector<std::vector<common::Cell>> by_room(building.rooms.size());
    for (int r = 0; r < g.height(); ++r) {
        for (int c = 0; c < g.width(); ++c) {
            const common::Cell cell{c, r};
            if (g.value(cell) != 0 || g.clearance_m(cell) < clearance_m) continue;
            const auto p = g.centre_of(cell);
            bool in_room = false;
            for (std::size_t i = 0; i < building.rooms.size(); ++i) {
                if (building.rooms[i].contains(p)) {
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

common::Point FreePointSampler::jitter(common::Cell c, std::mt19937_64& /*rng*/) const {
    // The cell centre: its clearance was measured there.
    return building_.grid.centre_of(c);
}

std::optional<common::Point> FreePointSampler::sample(std::mt19937_64& rng, double room_fraction) const {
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

WorkloadGenerator::WorkloadGenerator(WorkloadConfig config, const common::Building& building)
    : config_(config), sampler_(building, config.clearance_m), rng_(config.seed) {}

Submission WorkloadGenerator::make() {
    Submission s;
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

std::vector<Submission> WorkloadGenerator::due(common::Timestamp now) {
    std::vector<Submission> out;
    if (config_.tasks_per_hour <= 0.0) return out;
    std::exponential_distribution<double> gap(config_.tasks_per_hour / 3600.0);
    if (!next_) {
        next_ = common::add(config_.start.value_or(now), common::Seconds{gap(rng_)});
        if (!config_.start) return out;
    }
    // Bounded so a clock jump does not flood the server.
    while (*next_ <= now && out.size() < 100) {
        out.push_back(make());
        next_ = common::add(*next_, common::Seconds{gap(rng_)});
    }
    if (*next_ <= now) next_ = common::add(now, common::Seconds{gap(rng_)});
    std::erase_if(out, [](const Submission& s) { return s.points.empty(); });
    return out;
}

}  // namespace roomwise::sim
