#pragma once

#include <chrono>

namespace roomwise::domain {

/// Stored and wire timestamps: system_clock (UTC). Simulation time is also expressed in it.
using Timestamp = std::chrono::system_clock::time_point;
using Duration = std::chrono::system_clock::duration;
using Seconds = std::chrono::duration<double>;

/// Weekday as the thesis's table 3.4 counts it (ISO 8601: Monday = 1 ... Sunday = 7) and the
/// UTC time of day.
struct WeekTime {
    int iso_weekday = 1;
    std::chrono::seconds time_of_day{0};
};

[[nodiscard]] inline WeekTime week_time_of(Timestamp t) {
    using namespace std::chrono;
    const auto day = floor<days>(t);
    const weekday wd{sys_days{day}};
    return WeekTime{static_cast<int>(wd.iso_encoding()), duration_cast<seconds>(t - day)};
}

/// ISO weekday (Monday = 1 ... Sunday = 7) and UTC hour of day 0..23: the one-hour slot the
/// simulator's door schedule is keyed by (thesis table 3.4).
struct WeekHour {
    int iso_weekday = 1;
    int hour = 0;
};

/// The hour of the week of `t`, from week_time_of, so the weekday is computed in one place.
[[nodiscard]] inline WeekHour week_hour_of(Timestamp t) {
    const auto wt = week_time_of(t);
    return WeekHour{wt.iso_weekday,
                    static_cast<int>(std::chrono::duration_cast<std::chrono::hours>(wt.time_of_day).count())};
}

/// `t + d` for a fractional-second duration (simulated sub-steps, dwell times, retry delays).
[[nodiscard]] inline Timestamp add(Timestamp t, Seconds d) {
    return t + std::chrono::duration_cast<Duration>(d);
}

}  // namespace roomwise::domain
