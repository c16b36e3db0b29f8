#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "domain/building.hpp"
#include "domain/time.hpp"

namespace roomwise::services {

/// Why one door measurement was not stored. Each one is decided on its own: a bad reading
/// never keeps the good ones of the same message out (issue 14).
enum class MeasurementRejection {
    kUnknownDoor,  ///< no door of the building has this id
    kBadTime,      ///< the timestamp is no valid time (nanos out of range, ...)
    kInFuture,     ///< dated after the server's clock by more than the allowed skew
    kTooOld,       ///< dated before the horizon (a robot with a wrong clock)
};

/// The label of `r` in /metrics and in the robot's Ack: unknown_door, bad_time, future, too_old.
[[nodiscard]] std::string_view to_string(MeasurementRejection r);

/// Limits on a measurement's time, relative to the server's clock. Immutable.
struct MeasurementAdmissionConfig {
    /// A sensor clock may run this far ahead of the server's (robots sync on Welcome);
    /// --measurement-max-future-s.
    std::chrono::seconds max_ahead{300};
    /// Older measurements are refused: no fleet buffers a reading for longer.
    std::chrono::hours max_age{24 * 31};
    /// Nothing measured before this is accepted (the default, 2000-01-01, catches unset
    /// real-time clocks); --measurement-horizon.
    domain::Timestamp horizon =
        std::chrono::sys_days{std::chrono::year{2000} / std::chrono::January / 1};
};

/// A rejection and the sentence that explains it (with the values), for the robot's Ack.
struct MeasurementVerdict {
    MeasurementRejection reason;
    std::string message;
};

/// Whether the measurement comes from a robot or sensor now, or from imported history.
enum class MeasurementOrigin { kLive, kHistory };

/// Decides whether a measurement of `door` (known to the building or not) taken at
/// `measured_at` may be stored when the server's clock reads `now`; nullopt: admit it.
/// Imported history (kHistory) may be of any age, but never from the future.
[[nodiscard]] std::optional<MeasurementVerdict> admit_measurement(
    domain::DoorId door, bool door_known, domain::Timestamp measured_at, domain::Timestamp now,
    const MeasurementAdmissionConfig& config = {},
    MeasurementOrigin origin = MeasurementOrigin::kLive);

}  // namespace roomwise::services
