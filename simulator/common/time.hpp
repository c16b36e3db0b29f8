#pragma once

#include <chrono>

namespace roomwise::common {

/// Wire and simulation timestamps: system_clock (UTC), as google.protobuf.Timestamp.
using Timestamp = std::chrono::system_clock::time_point;
/// A simulated or wall duration in (fractional) seconds.
using Seconds = std::chrono::duration<double>;

/// ISO weekday (Monday = 1 ... Sunday = 7) and UTC hour of day 0..23 of `t`, the slot the
/// open-possibility table (thesis table 3.4) is keyed by.
struct WeekHour {
    int iso_weekday = 1;
    int hour = 0;
};

[[nodiscard]] inline WeekHour week_hour_of(Timestamp t) {
    using namespace std::chrono;
    const auto day = floor<days>(t);
    const weekday wd{sys_days{day}};
    const auto since_midnight = duration_cast<hours>(t - day);
    return WeekHour{static_cast<int>(wd.iso_encoding()), static_cast<int>(since_midnight.count())};
}

/// `t + d` for a fractional-second duration.
[[nodiscard]] inline Timestamp add(Timestamp t, Seconds d) {
    return t + std::chrono::duration_cast<Timestamp::duration>(d);
}

}  // namespace roomwise::common
