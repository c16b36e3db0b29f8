#pragma once

#include <chrono>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "allocator/door_outlook.hpp"
#include "domain/fleet_state.hpp"
#include "domain/time.hpp"
#include "services/door_prediction_source.hpp"

namespace roomwise::services {

/// One hour of a door's forecast.
struct HourForecast {
    domain::Timestamp start{};  ///< the hour's start (UTC, on the hour)
    domain::Timestamp at{};     ///< the instant the model is asked about: start + 30 min
    double p_open = 0.5;
    double uncertainty = 0.0;
};

/// What the forecast of one door holds.
struct DoorForecast {
    domain::DoorId door = 0;
    std::vector<HourForecast> hours;  ///< in the order the hours were asked for
    /// The first time >= now (within the rule's horizon) at which the door is likely open;
    /// nullopt when there is none.
    std::optional<domain::Timestamp> next_likely_open;
    std::string description;  ///< DoorPredictionSource::describe
};

/// When a door counts as "likely open", and how far ahead to look. Immutable; the caller
/// validates (0 < threshold <= 1, horizon > 0, step > 0, hold >= 0).
struct NextOpenRule {
    double threshold = 0.5;
    domain::Duration horizon = std::chrono::hours(12);
    /// Resolution of the search: times are multiples of it since the epoch (or now itself).
    domain::Duration step = std::chrono::minutes(5);
    /// A door's last measurement holds this long, as in the allocator's outlook
    /// (allocator::OutlookConfig::observation_hold_s): seen closed 2 minutes ago is closed now.
    double observation_hold_s = allocator::OutlookConfig{}.observation_hold_s;
};

/// The 24 hours of ISO weekday `iso_weekday` (1..7, precondition), hour 0 first, each at its
/// next occurrence: the first whose middle (hh:30) is not before `now`. So the hours of today
/// still to come (and the current one until its middle) are today's, the others next week's.
[[nodiscard]] std::vector<domain::Timestamp> weekday_hours(domain::Timestamp now, int iso_weekday);

/// `count` consecutive hour starts from `first` rounded down to the hour.
[[nodiscard]] std::vector<domain::Timestamp> consecutive_hours(domain::Timestamp first, int count);

/// The forecast of each door in `doors` (in that order): the source's probability and
/// uncertainty at the middle of each hour of `hour_starts`, and the next time from `now` at
/// which the door is likely open (allocator::DoorOutlook::next_at_least over the rule's
/// horizon, the doors' last measurements holding as the allocator takes them).
[[nodiscard]] std::vector<DoorForecast> forecast_doors(domain::Timestamp now,
                                                       const DoorPredictionSource& source,
                                                       std::span<const domain::DoorState> doors,
                                                       std::span<const domain::Timestamp> hour_starts,
                                                       const NextOpenRule& rule);

}  // namespace roomwise::services
