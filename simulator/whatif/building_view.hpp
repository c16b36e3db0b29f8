#pragma once

#include <vector>

#include "domain/open_possibility.hpp"
#include "common/building.hpp"
#include "simulator/door_schedule.hpp"
#include "world/world.hpp"

namespace roomwise::whatif {

/// The building as robots and simulator get it from GetBuilding (grid values 0 free, 100
/// occupied, -1 unknown; rooms, doors, stations), made from the server's world directly instead
/// of over the wire.
[[nodiscard]] common::Building building_view(const world::World& world);

/// One line of the simulator's ground truth (roomwise-sim --truth-out).
struct TruthRow {
    int door_id = 0;
    int iso_weekday = 1;
    int hour = 0;
    double open_probability = 0.0;
};

/// The simulator's ground truth: every door's open probability per ISO weekday 1..7 and hour
/// 0..23 from `schedule` (the room kind picks the profile).
[[nodiscard]] std::vector<TruthRow> ground_truth(const sim::DoorSchedule& schedule,
                                                 const common::Building& building);

/// The oracle's table rows: the truth as one-hour slots whose prior is the truth, as the
/// server loads the truth file under --oracle (app::as_open_possibilities).
[[nodiscard]] std::vector<domain::OpenPossibility> oracle_rows(const std::vector<TruthRow>& truth);

}  // namespace roomwise::whatif
