#pragma once

#include <string>
#include <vector>

#include "domain/building.hpp"
#include "simulator/door_schedule.hpp"

namespace roomwise::sim {

/// One line of the ground truth (roomwise-sim --truth-out; the oracle's table).
struct TruthRow {
    int door_id = 0;
    int room_id = 0;
    std::string room_kind;
    int iso_weekday = 1;  ///< 1..7
    int hour = 0;         ///< 0..23, UTC
    double open_probability = 0.0;
};

/// Every door's open probability per ISO weekday and hour from `schedule` (the door's room
/// kind picks the profile), door by door.
[[nodiscard]] std::vector<TruthRow> ground_truth(const DoorSchedule& schedule,
                                                 const domain::Building& building);

}  // namespace roomwise::sim
