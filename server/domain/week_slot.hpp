#pragma once

#include <chrono>
#include <compare>

#include "domain/time.hpp"

namespace roomwise::domain {

/// A slot of the week as the open-possibility table counts them (thesis table 3.4): the UTC
/// ISO weekday and which `slot_length` stretch of the UTC day.
struct WeekSlot {
    int iso_weekday = 1;            ///< Monday = 1 ... Sunday = 7
    int slot = 0;                   ///< 0 .. slots per day - 1
    std::chrono::seconds start{0};  ///< time of day the slot starts (inclusive); it ends at
                                    ///< start + slot_length (exclusive)
    auto operator<=>(const WeekSlot&) const = default;
};

/// The slot `t` falls in, with slots of `slot_length` from UTC midnight: the one function that
/// says which slot a time belongs to (the store's counts, the allocator's table and the
/// predictors all use it). Precondition: `slot_length` divides 24 h.
[[nodiscard]] inline WeekSlot week_slot_of(Timestamp t, std::chrono::minutes slot_length) {
    const auto wt = week_time_of(t);
    const auto slot_s = std::chrono::duration_cast<std::chrono::seconds>(slot_length);
    const auto slot = static_cast<int>(wt.time_of_day / slot_s);
    return WeekSlot{wt.iso_weekday, slot, slot * slot_s};
}

/// The position of `s` in a week of `slots_per_day` slots a day, Monday's first slot 0.
[[nodiscard]] inline int week_index(const WeekSlot& s, int slots_per_day) {
    return (s.iso_weekday - 1) * slots_per_day + s.slot;
}

}  // namespace roomwise::domain
