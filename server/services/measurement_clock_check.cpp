#include "services/measurement_clock_check.hpp"

#include <string>

#include "absl/strings/str_cat.h"
#include "absl/time/time.h"

namespace roomwise::services {
namespace {
std::string rfc3339(domain::Timestamp t) {
    return absl::FormatTime("%Y-%m-%dT%H:%M:%SZ", absl::FromChrono(t), absl::UTCTimeZone());
}
}  // namespace

absl::Status check_measured_at(domain::Timestamp measured_at, domain::Timestamp now,
                               const MeasurementClockPolicy& policy, std::string_view field) {
    if (measured_at > now + policy.max_future) {
        return absl::InvalidArgumentError(absl::StrCat(
            std::string(field), " is ", rfc3339(measured_at), ", more than ",
            policy.max_future.count(), " s after the server's clock (", rfc3339(now), ")"));
    }
    if (measured_at < policy.horizon) {
        return absl::InvalidArgumentError(
            absl::StrCat(std::string(field), " is ", rfc3339(measured_at), ", before the horizon ",
                         rfc3339(policy.horizon)));
    }
    return absl::OkStatus();
}

}  // namespace roomwise::services
