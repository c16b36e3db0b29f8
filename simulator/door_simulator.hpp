#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "domain/geometry.hpp"
#include "domain/time.hpp"
#include "simulator/door_schedule.hpp"

namespace roomwise::sim {

/// A door as the simulator knows it.
struct SimDoor {
    int id = 0;
    domain::Point2 position;
    int room_id = 0;
    std::string room_kind;
};

/// One door's simulated state (thesis table 4.1).
struct DoorStateValue {
    int door_id = 0;
    domain::Point2 position;
    bool open = false;
    domain::Timestamp since;
};

/// Samples door states from the schedule: each door holds a state for a random dwell time,
/// then draws open with the schedule's probability at that moment. Seeded per door, so the
/// sequence of a door does not depend on the others or on how often advance() is called.
class DoorSimulator {
public:
    DoorSimulator(const DoorSchedule& schedule, std::vector<SimDoor> doors, uint64_t seed);

    /// Bring every door up to `now` (simulated).
    void advance(domain::Timestamp now);
    [[nodiscard]] std::vector<DoorStateValue> states() const;

private:
    struct Track {
        SimDoor door;
        std::mt19937_64 rng;
        bool started = false;
        bool open = false;
        domain::Timestamp since;
        domain::Timestamp next_change;
    };
    void resample(Track& t, domain::Timestamp at);

    const DoorSchedule& schedule_;
    std::vector<Track> tracks_;
};

}  // namespace roomwise::sim
