#pragma once

#include <cstddef>
#include <string_view>

#include "absl/status/status.h"
#include "domain/robot_factsheet.hpp"
#include "roomwise/v1/robot_link.pb.h"

/// A robot's factsheet between the wire (roomwise.v1.RobotFactsheet, in Hello, in
/// RobotMessage.factsheet and on roomwise.v1.Robot) and the domain value the stores keep.
namespace roomwise::api {

/// Each string of a factsheet (names, kinematic, an action type) at most this many bytes.
inline constexpr std::size_t kMaxFactsheetTextBytes = 256;
/// Each list of a factsheet (localization and navigation types, actions) at most this long.
inline constexpr std::size_t kMaxFactsheetListEntries = 256;

/// OK, or INVALID_ARGUMENT naming the first bad field under `field` ("hello.factsheet.
/// series_name is 300 bytes; ..."): a string over kMaxFactsheetTextBytes or with a NUL, a list
/// over kMaxFactsheetListEntries, a speed or load that is not finite or negative.
[[nodiscard]] absl::Status validate_factsheet(const v1::RobotFactsheet& f, std::string_view field);

/// The domain value; received_at is left unset (the server stamps it when it stores it).
[[nodiscard]] domain::RobotFactsheet factsheet_from_proto(const v1::RobotFactsheet& f);
void to_proto(const domain::RobotFactsheet& f, v1::RobotFactsheet* out);

}  // namespace roomwise::api
