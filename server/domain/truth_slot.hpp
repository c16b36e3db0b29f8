#pragma once

#include <chrono>

#include "domain/open_possibility.hpp"

namespace roomwise::domain {

/// The one-hour slot (`hour` 0..23 UTC of ISO weekday `iso_weekday`) of `door` whose prior and
/// value are a known open probability `p` (0..1): the ground truth as a table row, as the
/// oracle allocates with it (roomwise-server --oracle, roomwise-whatif's oracle).
[[nodiscard]] inline OpenPossibility truth_slot(DoorId door, int iso_weekday, int hour, double p) {
    OpenPossibility s;
    s.door_id = door;
    s.iso_weekday = iso_weekday;
    s.slot_start = std::chrono::hours(hour);
    s.slot_end = std::chrono::hours(hour + 1);
    s.init_possibility = p;
    s.possibility = p;
    return s;
}

}  // namespace roomwise::domain
