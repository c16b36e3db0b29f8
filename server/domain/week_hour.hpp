#pragma once

#include <chrono>

#include "domain/time.hpp"

namespace roomwise::domain {

/// ISO weekday (Monday = 1 ... Sunday = 7) and UTC hour of day 0..23: the one-hour slot the
/// simulator's door schedule is keyed by (thesis table 3.4).
struct WeekHour {
    int iso_weekday = 1;
    int hour = 0;
};

/// The slot of `t`, from week_time_of (time.hpp), so the weekday is computed in one place.
[[nodiscard]] inline WeekHour week_hour_of(Timestamp t) {
    const auto wt = week_time_of(t);
    return WeekHour{wt.iso_weekday,
                    static_cast<int>(std::chrono::duration_cast<std::chrono::hours>(wt.time_of_day).count())};
}

}  // namespace roomwise::domain
