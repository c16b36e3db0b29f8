#pragma once

#include <chrono>
#include <functional>
#include <vector>

#include "domain/measurement.hpp"
#include "domain/time.hpp"
#include "prediction/predictor.hpp"

namespace roomwise::prediction::testing {

using namespace std::chrono;

/// Monday 2026-01-05 00:00 UTC.
inline domain::Timestamp monday() { return sys_days{year{2026} / January / 5}; }

/// `door` at day `day` (0 = monday()), hour and minute.
inline domain::Timestamp at(int day, int hour, int minute = 0) {
    return monday() + days(day) + hours(hour) + minutes(minute);
}

/// True on weekdays 10:00-12:00: the door of the known-answer test.
inline bool open_10_to_12_on_weekdays(domain::Timestamp t) {
    const auto wt = domain::week_time_of(t);
    const auto h = wt.time_of_day.count() / 3600;
    return wt.iso_weekday <= 5 && h >= 10 && h < 12;
}

/// Feeds `model` one measurement of `door` every `every` in [from, to) with the state `open(t)`.
inline void feed(Predictor& model, domain::DoorId door, domain::Timestamp from,
                 domain::Timestamp to, minutes every,
                 const std::function<bool(domain::Timestamp)>& open) {
    for (auto t = from; t < to; t += every) model.observe(door, t, open(t));
}

}  // namespace roomwise::prediction::testing
