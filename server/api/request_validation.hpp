#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "google/protobuf/timestamp.pb.h"
#include "roomwise/v1/environment.pb.h"
#include "roomwise/v1/tasks.pb.h"
#include "services/ports/task_store.hpp"

/// Checks on the user API's request messages before anything is read or stored: one function
/// per message, each error INVALID_ARGUMENT naming the field and the value (shortened when long).
/// Rules that belong to the domain (priorities, points on the map, description size) are
/// services::TaskSubmission's; this is what the wire types alone can tell.
namespace roomwise::api {

/// Robot ids on the wire: 1..kMaxRobotIdBytes bytes, no control characters.
inline constexpr std::size_t kMaxRobotIdBytes = 128;
/// Page tokens the server hands out are a few dozen bytes; anything longer is not one of them.
inline constexpr std::size_t kMaxPageTokenBytes = 256;
/// A cancel reason is sent to the robot and logged.
inline constexpr std::size_t kMaxReasonBytes = 1024;

/// `value` shortened to at most `max_bytes` for an error message ("..." marks a cut).
[[nodiscard]] std::string shorten(std::string_view value, std::size_t max_bytes = 64);

/// A google.protobuf.Timestamp inside its documented range (0001-01-01 .. 9999-12-31,
/// nanos 0..999,999,999).
[[nodiscard]] absl::Status validate_timestamp(const google::protobuf::Timestamp& t,
                                              std::string_view field);
/// A robot id: 1..128 bytes without control characters (NUL cannot be stored at all).
[[nodiscard]] absl::Status validate_robot_id(std::string_view id, std::string_view field);
/// Text without NUL bytes (PostgreSQL text cannot hold them; the client library would cut the
/// string there)
/// and at most `max_bytes` long.
[[nodiscard]] absl::Status validate_text(std::string_view text, std::string_view field,
                                         std::size_t max_bytes);
/// A page token as the client sent it: at most kMaxPageTokenBytes (its content is the
/// repository's to decode).
[[nodiscard]] absl::Status validate_page_token(std::string_view token);

[[nodiscard]] absl::Status validate(const v1::SubmitTaskRequest& r);
[[nodiscard]] absl::Status validate(const v1::SubmitChainRequest& r);
[[nodiscard]] absl::Status validate(const v1::CancelTaskRequest& r);
[[nodiscard]] absl::Status validate(const v1::ListOpenPossibilitiesRequest& r);
/// ListDoorPredictions: weekday 0..7, start_time (1970..2200) not with weekday, hours 0..168
/// and not with weekday, door_id >= 0, threshold 0..1 (0 = default), horizon_hours 0..168.
[[nodiscard]] absl::Status validate(const v1::ListDoorPredictionsRequest& r);
[[nodiscard]] absl::Status validate(const v1::ListMeasurementsRequest& r);
[[nodiscard]] absl::Status validate(const v1::UpdateChargingStationRequest& r);
/// Readings in one import call; more are INVALID_ARGUMENT (split the file into calls).
inline constexpr std::size_t kMaxImportReadings = 10000;
/// The import as a whole: a source name (1..64 bytes, no control characters), at most
/// kMaxImportReadings readings, each with an id of 1..128 bytes. A reading's door and time
/// are the service's to decide, one by one.
[[nodiscard]] absl::Status validate(const v1::ImportMeasurementsRequest& r);

/// At most this many readings per ReportDoorStates call (a sensor gateway batches a second).
inline constexpr std::size_t kMaxSensorReadings = 1000;

/// A sensor name of 1..64 bytes without ':' or control characters, 1..kMaxSensorReadings
/// readings, each with an id of 1..128 bytes. Doors and times are decided per reading.
[[nodiscard]] absl::Status validate(const v1::ReportDoorStatesRequest& r);

/// A ListTasks request checked and turned into the task store's filter (AIP-158 fields:
/// page_size >= 0, known status/type enum values, a robot id, valid creation bounds).
[[nodiscard]] absl::StatusOr<services::TaskFilter> task_filter_from_proto(const v1::ListTasksRequest& r);

}  // namespace roomwise::api
