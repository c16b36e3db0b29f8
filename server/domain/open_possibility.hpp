#pragma once

#include <chrono>

#include "domain/building.hpp"
#include "domain/time.hpp"

namespace roomwise::domain {

/// One row of thesis table 3.4: a door's open possibility for one weekday and time slot.
struct OpenPossibility {
    DoorId door_id = 0;
    int iso_weekday = 1;                     ///< Monday = 1 ... Sunday = 7
    std::chrono::seconds slot_start{0};      ///< time of day, inclusive
    std::chrono::seconds slot_end{0};        ///< time of day, exclusive
    double init_possibility = 0.5;           ///< prior, 0..1
    double possibility = 0.5;                ///< learned statistic, 0..1
    long opened = 0;                         ///< measurements that saw the door open
    long total = 0;                          ///< measurements in this slot
};

/// Read access to the open-possibility table, as the allocator needs it.
class OpenPossibilityLookup {
public:
    virtual ~OpenPossibilityLookup() = default;
    /// The open possibility of `door` at time `at` (its weekday and slot).
    [[nodiscard]] virtual double possibility(DoorId door, Timestamp at) const = 0;
    /// The probability that `door` is open when a robot expected at `at` arrives, the arrival
    /// anywhere in [at - half_width, at + half_width]. By default the possibility at `at` (the
    /// thesis's table has hour slots; a model that varies within minutes overrides it).
    [[nodiscard]] virtual double possibility_around(DoorId door, Timestamp at,
                                                    Duration /*half_width*/) const {
        return possibility(door, at);
    }
};

}  // namespace roomwise::domain
