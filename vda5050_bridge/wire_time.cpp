#include "vda5050_bridge/wire_time.hpp"

#include "absl/time/time.h"

namespace roomwise::vda5050 {

std::string format_wire_time(domain::Timestamp t) {
    return absl::FormatTime("%Y-%m-%dT%H:%M:%E3SZ", absl::FromChrono(t), absl::UTCTimeZone());
}

std::optional<domain::Timestamp> parse_wire_time(std::string_view text) {
    absl::Time t;
    std::string err;
    if (!absl::ParseTime(absl::RFC3339_full, std::string(text), &t, &err)) return std::nullopt;
    return absl::ToChronoTime(t);
}

}  // namespace roomwise::vda5050
