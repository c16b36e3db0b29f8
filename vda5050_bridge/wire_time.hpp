#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "domain/time.hpp"

namespace roomwise::vda5050 {

/// A VDA 5050 timestamp: ISO 8601 UTC with milliseconds, "2017-04-15T11:40:03.123Z".
[[nodiscard]] std::string format_wire_time(domain::Timestamp t);
/// Parses ISO 8601 / RFC 3339 date-times ("...Z" or "+hh:mm", any fraction); nullopt otherwise.
[[nodiscard]] std::optional<domain::Timestamp> parse_wire_time(std::string_view text);

}  // namespace roomwise::vda5050
