#include "api/request_validation.hpp"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "api/convert.hpp"
#include "services/fleet_events.hpp"

namespace roomwise::api {
namespace {

// google/protobuf/timestamp.proto: 0001-01-01T00:00:00Z .. 9999-12-31T23:59:59.999999999Z.
constexpr std::int64_t kMinTimestampSeconds = -62'135'596'800;
constexpr std::int64_t kMaxTimestampSeconds = 253'402'300'799;

// Debian's Abseil has its own string_view: spell std ones as absl's for StrCat.
absl::string_view sv(std::string_view s) { return {s.data(), s.size()}; }

absl::Status invalid(std::string_view field, std::string_view what) {
    return absl::InvalidArgumentError(absl::StrCat(sv(field), " ", sv(what)));
}

}  // namespace

std::string shorten(std::string_view value, std::size_t max_bytes) {
    if (value.size() <= max_bytes) return std::string(value);
    return absl::StrCat(sv(value.substr(0, max_bytes)), "... (", value.size(), " bytes)");
}

absl::Status validate_timestamp(const google::protobuf::Timestamp& t, std::string_view field) {
    if (t.seconds() < kMinTimestampSeconds || t.seconds() > kMaxTimestampSeconds || t.nanos() < 0 ||
        t.nanos() > 999'999'999) {
        return invalid(field, absl::StrCat("must be a timestamp between 0001-01-01 and 9999-12-31, "
                                           "got seconds ",
                                           t.seconds(), " nanos ", t.nanos()));
    }
    return absl::OkStatus();
}

absl::Status validate_robot_id(std::string_view id, std::string_view field) {
    if (id.empty() || id.size() > kMaxRobotIdBytes) {
        return invalid(field, absl::StrCat("must be 1..", kMaxRobotIdBytes, " characters, got ",
                                           id.size(), " ('", shorten(id), "')"));
    }
    for (std::size_t i = 0; i < id.size(); ++i) {
        const auto c = static_cast<unsigned char>(id[i]);
        if (c < 0x20 || c == 0x7f) {
            return invalid(field, absl::StrCat("must not contain control characters, got byte ",
                                               static_cast<int>(c), " at offset ", i));
        }
    }
    return absl::OkStatus();
}

absl::Status validate_text(std::string_view text, std::string_view field, std::size_t max_bytes) {
    if (text.size() > max_bytes) {
        return invalid(
            field, absl::StrCat("is ", text.size(), " bytes; at most ", max_bytes, " are allowed"));
    }
    if (auto nul = text.find('\0'); nul != std::string_view::npos) {
        return invalid(field,
                       absl::StrCat("must not contain NUL bytes, found one at offset ", nul));
    }
    return absl::OkStatus();
}

absl::Status validate_page_token(std::string_view token) {
    if (token.size() > kMaxPageTokenBytes) {
        return invalid("page_token", absl::StrCat("is ", token.size(),
                                                  " bytes; pass a next_page_token unchanged ('",
                                                  shorten(token, 32), "')"));
    }
    if (token.find('\0') != std::string_view::npos) {
        return invalid("page_token",
                       "must not contain NUL bytes: pass a next_page_token unchanged");
    }
    return absl::OkStatus();
}

absl::Status validate(const v1::SubmitTaskRequest& r) {
    if (!r.has_target()) return absl::InvalidArgumentError("target is required");
    if (r.dependency() < 0) {
        return invalid("dependency", absl::StrCat("must be a task id, got ", r.dependency()));
    }
    if (r.has_earliest_start()) {
        if (auto st = validate_timestamp(r.earliest_start(), "earliest_start"); !st.ok()) return st;
    }
    if (r.has_deadline()) {
        if (auto st = validate_timestamp(r.deadline(), "deadline"); !st.ok()) return st;
    }
    return absl::OkStatus();
}

absl::Status validate(const v1::SubmitChainRequest& r) {
    if (r.has_earliest_start()) {
        if (auto st = validate_timestamp(r.earliest_start(), "earliest_start"); !st.ok()) return st;
    }
    if (r.has_deadline()) {
        if (auto st = validate_timestamp(r.deadline(), "deadline"); !st.ok()) return st;
    }
    return absl::OkStatus();
}

absl::Status validate(const v1::CancelTaskRequest& r) {
    return validate_text(r.reason(), "reason", kMaxReasonBytes);
}

absl::Status validate(const v1::ListOpenPossibilitiesRequest& r) {
    if (r.weekday() < 0 || r.weekday() > 7) {
        return invalid(
            "weekday",
            absl::StrCat("must be 1 (Monday) .. 7 (Sunday) or 0 for any, got ", r.weekday()));
    }
    if (r.door_id() < 0) {
        return invalid("door_id",
                       absl::StrCat("must be a door id or 0 for any, got ", r.door_id()));
    }
    return absl::OkStatus();
}

absl::Status validate(const v1::ListDoorPredictionsRequest& r) {
    // The hours predicted must stay inside system_clock's 64-bit nanoseconds (1677..2262).
    constexpr std::int64_t kMinPredictionSeconds = 0;              // 1970-01-01
    constexpr std::int64_t kMaxPredictionSeconds = 7'258'118'400;  // 2200-01-01
    constexpr int kMaxHours = 168;
    if (r.weekday() < 0 || r.weekday() > 7) {
        return invalid("weekday", absl::StrCat("must be 1 (Monday) .. 7 (Sunday), or 0 for the "
                                               "hours from start_time or now, got ",
                                               r.weekday()));
    }
    if (r.has_start_time()) {
        if (r.weekday() != 0) {
            return invalid("start_time", absl::StrCat("cannot be given with weekday (", r.weekday(),
                                                      "): choose one"));
        }
        const auto& t = r.start_time();
        if (t.seconds() < kMinPredictionSeconds || t.seconds() >= kMaxPredictionSeconds ||
            t.nanos() < 0 || t.nanos() > 999'999'999) {
            return invalid("start_time",
                           absl::StrCat("must be between 1970-01-01 and 2200-01-01, got seconds ",
                                        t.seconds(), " nanos ", t.nanos()));
        }
    }
    if (r.hours() < 0 || r.hours() > kMaxHours) {
        return invalid("hours", absl::StrCat("must be 1..", kMaxHours, " or 0 for 24, got ",
                                             r.hours()));
    }
    if (r.hours() != 0 && r.weekday() != 0) {
        return invalid("hours", absl::StrCat("cannot be given with weekday (a weekday has 24), got ",
                                             r.hours()));
    }
    if (r.door_id() < 0) {
        return invalid("door_id", absl::StrCat("must be a door id or 0 for every door, got ",
                                               r.door_id()));
    }
    if (!(r.threshold() >= 0.0 && r.threshold() <= 1.0)) {
        return invalid("threshold", absl::StrCat("must be in (0, 1], or 0 for 0.5, got ",
                                                 r.threshold()));
    }
    if (r.horizon_hours() < 0 || r.horizon_hours() > kMaxHours) {
        return invalid("horizon_hours", absl::StrCat("must be 1..", kMaxHours,
                                                     " or 0 for 12, got ", r.horizon_hours()));
    }
    return absl::OkStatus();
}

absl::Status validate(const v1::ListMeasurementsRequest& r) {
    if (r.page_size() < 0) {
        return invalid("page_size", absl::StrCat("must not be negative, got ", r.page_size()));
    }
    if (r.door_id() < 0) {
        return invalid("door_id",
                       absl::StrCat("must be a door id or 0 for any, got ", r.door_id()));
    }
    if (!r.robot_id().empty()) {
        if (auto st = validate_robot_id(r.robot_id(), "robot_id"); !st.ok()) return st;
    }
    return validate_page_token(r.page_token());
}

absl::Status validate(const v1::UpdateChargingStationRequest& r) {
    if (!from_proto(r.status())) {
        return invalid("status", absl::StrCat("must be a station status, got ", r.status()));
    }
    if (!std::isfinite(r.battery_level()) || r.battery_level() < 0 || r.battery_level() > 100) {
        return invalid("battery_level",
                       absl::StrCat("must be a percentage 0..100, got ", r.battery_level()));
    }
    if (!std::isfinite(r.remaining_seconds()) || r.remaining_seconds() < 0) {
        return invalid("remaining_seconds",
                       absl::StrCat("must be >= 0, got ", r.remaining_seconds()));
    }
    if (!r.robot_id().empty()) return validate_robot_id(r.robot_id(), "robot_id");
    return absl::OkStatus();
}

namespace {

/// The readings of an import or a sensor report: 1..`max` of them, each id 1..128 bytes.
template <typename Readings>
absl::Status validate_readings(const Readings& readings, std::size_t max) {
    if (readings.empty()) return invalid("readings", "must hold at least one reading");
    if (static_cast<std::size_t>(readings.size()) > max) {
        return invalid("readings", absl::StrCat("holds ", readings.size(), " readings; at most ",
                                                max, " per call"));
    }
    for (int i = 0; i < readings.size(); ++i) {
        const auto& id = readings.Get(i).id();
        if (id.empty() || id.size() > 128) {
            return invalid(absl::StrCat("readings[", i, "].id"),
                           absl::StrCat("must be 1..128 bytes, got ", id.size()));
        }
        if (auto st = validate_text(id, absl::StrCat("readings[", i, "].id"), 128); !st.ok()) return st;
    }
    return absl::OkStatus();
}

}  // namespace

absl::Status validate(const v1::ImportMeasurementsRequest& r) {
    if (auto st = validate_robot_id(r.source(), "source"); !st.ok()) return st;
    if (r.source().size() > 64) {
        return invalid("source", absl::StrCat("must be 1..64 bytes, got ", r.source().size()));
    }
    if (r.source().starts_with(services::kSensorSourcePrefix)) {
        return invalid("source", absl::StrCat("must not start with '", std::string(services::kSensorSourcePrefix),
                                              "' (reserved for door sensors, ReportDoorStates)"));
    }
    return validate_readings(r.readings(), kMaxImportReadings);
}

absl::Status validate(const v1::ReportDoorStatesRequest& r) {
    if (auto st = validate_robot_id(r.sensor(), "sensor"); !st.ok()) return st;
    if (r.sensor().size() > 64) {
        return invalid("sensor", absl::StrCat("must be 1..64 bytes, got ", r.sensor().size()));
    }
    if (r.sensor().find(':') != std::string::npos) {
        return invalid("sensor", absl::StrCat("must not contain ':', got '", r.sensor(), "'"));
    }
    return validate_readings(r.readings(), kMaxSensorReadings);
}

absl::StatusOr<services::TaskFilter> task_filter_from_proto(const v1::ListTasksRequest& r) {
    if (r.page_size() < 0) {
        return invalid("page_size", absl::StrCat("must not be negative, got ", r.page_size()));
    }
    if (auto st = validate_page_token(r.page_token()); !st.ok()) return st;
    services::TaskFilter f;
    if (r.status() != v1::TASK_STATUS_UNSPECIFIED) {
        f.status = from_proto(r.status());
        if (!f.status) return invalid("status", absl::StrCat("is unknown: ", r.status()));
    }
    if (r.type() != v1::TASK_TYPE_UNSPECIFIED) {
        f.type = from_proto(r.type());
        if (!f.type) return invalid("type", absl::StrCat("is unknown: ", r.type()));
    }
    if (!r.robot_id().empty()) {
        if (auto st = validate_robot_id(r.robot_id(), "robot_id"); !st.ok()) return st;
        f.robot_id = r.robot_id();
    }
    if (r.has_created_after()) {
        if (auto st = validate_timestamp(r.created_after(), "created_after"); !st.ok()) return st;
        f.created_after = from_proto(r.created_after());
    }
    if (r.has_created_before()) {
        if (auto st = validate_timestamp(r.created_before(), "created_before"); !st.ok()) return st;
        f.created_before = from_proto(r.created_before());
    }
    return f;
}

}  // namespace roomwise::api
