#include "simulator/door_simulator.hpp"
#include "domain/time.hpp"

namespace roomwise::sim {

DoorSimulator::DoorSimulator(const DoorSchedule& schedule, std::vector<SimDoor> doors, uint64_t seed)
    : schedule_(schedule) {
    for (auto& d : doors) {
        const uint64_t door_seed = seed ^ (0x9E3779B97F4A7C15ULL * static_cast<uint64_t>(d.id + 1));
        tracks_.push_back(Track{std::move(d), std::mt19937_64(door_seed), false, false, {}, {}});
    }
}

void DoorSimulator::resample(Track& t, domain::Timestamp at) {
    const double p = schedule_.open_probability(t.door.id, t.door.room_kind, at);
    std::bernoulli_distribution open(p);
    std::uniform_real_distribution<double> dwell(schedule_.dwell_min().count(), schedule_.dwell_max().count());
    t.open = open(t.rng);
    t.since = at;
    t.next_change = domain::add(at, domain::Seconds{dwell(t.rng)});
}

void DoorSimulator::advance(domain::Timestamp now) {
    for (auto& t : tracks_) {
        if (!t.started) {
            t.started = true;
            resample(t, now);
            continue;
        }
        // Catch up dwell by dwell; after a long pause (clock jump) start afresh at now.
        int steps = 0;
        while (t.next_change <= now && steps++ < 10000) resample(t, t.next_change);
        if (t.next_change <= now) resample(t, now);
    }
}

std::vector<DoorStateValue> DoorSimulator::states() const {
    std::vector<DoorStateValue> out;
    out.reserve(tracks_.size());
    for (const auto& t : tracks_) out.push_back({t.door.id, t.door.position, t.open, t.since});
    return out;
}

}  // namespace roomwise::sim
