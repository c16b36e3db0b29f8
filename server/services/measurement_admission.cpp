#include "services/measurement_admission.hpp"

#include "absl/strings/str_cat.h"
#include "absl/time/time.h"

namespace roomwise::services {
namespace {

std::string rfc3339(domain::Timestamp t) {
    return absl::FormatTime(absl::RFC3339_full, absl::FromChrono(t), absl::UTCTimeZone());
}

}  // namespace

std::string_view to_string(MeasurementRejection r) {
    switch (r) {
        case MeasurementRejection::kUnknownDoor: return "unknown_door";
        case MeasurementRejection::kBadTime: return "bad_time";
        case MeasurementRejection::kInFuture: return "future";
        case MeasurementRejection::kTooOld: return "too_old";
    }
    return "unknown";
}

std::optional<MeasurementVerdict> admit_measurement(domain::DoorId door, bool door_known,
                                                    domain::Timestamp measured_at,
                                                    domain::Timestamp now,
                                                    const MeasurementAdmissionConfig& config,
                                                    MeasurementOrigin origin) {
    if (!door_known) {
        return MeasurementVerdict{MeasurementRejection::kUnknownDoor,
                                  absl::StrCat("door_id ", door, " is no door of this building")};
    }
    if (measured_at > now + config.max_ahead) {
        return MeasurementVerdict{
            MeasurementRejection::kInFuture,
            absl::StrCat("measured_at ", rfc3339(measured_at), " is more than ",
                         config.max_ahead.count(), " s after the server's clock (", rfc3339(now),
                         "); check the robot's clock")};
    }
    if (origin == MeasurementOrigin::kHistory) return std::nullopt;
    if (measured_at < config.horizon) {
        return MeasurementVerdict{
            MeasurementRejection::kTooOld,
            absl::StrCat("measured_at ", rfc3339(measured_at), " is before the horizon ",
                         rfc3339(config.horizon), " (--measurement-horizon); check the robot's clock")};
    }
    if (measured_at < now - config.max_age) {
        return MeasurementVerdict{
            MeasurementRejection::kTooOld,
            absl::StrCat("measured_at ", rfc3339(measured_at), " is more than ",
                         config.max_age.count() / 24, " days before the server's clock (",
                         rfc3339(now), "); check the robot's clock")};
    }
    return std::nullopt;
}

}  // namespace roomwise::services
