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

}  // namespace roomwise::domain
