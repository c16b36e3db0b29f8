#pragma once

#include <chrono>
#include <string_view>

#include "absl/status/status.h"
#include "domain/time.hpp"

namespace roomwise::services {

/// What a measurement's timestamp may be, relative to the server's clock (issue 16 item 6):
/// a robot with a wrong clock must not poison slots far in the past or the future.
struct MeasurementClockPolicy {
    /// Accepted ahead of the server's clock (clock skew, in the clock's own time).
    std::chrono::seconds max_future{300};
    /// Nothing measured before this is accepted (the default, 2000-01-01, catches unset RTCs).
    domain::Timestamp horizon =
        std::chrono::sys_days{std::chrono::year{2000} / std::chrono::January / 1};
};

/// OK, or INVALID_ARGUMENT naming `field` and the value, when `measured_at` is more than
/// max_future after `now` or before the horizon.
[[nodiscard]] absl::Status check_measured_at(domain::Timestamp measured_at, domain::Timestamp now,
                                             const MeasurementClockPolicy& policy,
                                             std::string_view field);

}  // namespace roomwise::services
