#include "domain/fleet_state.hpp"

#include <array>
#include <utility>

namespace roomwise::domain {
namespace {
constexpr std::array<std::pair<StationStatus, std::string_view>, 4> kStationNames{{
    {StationStatus::kFree, "Free"},
    {StationStatus::kCharging, "Charging"},
    {StationStatus::kChargingFinished, "ChargingFinished"},
    {StationStatus::kReserved, "Reserved"},
}};
}  // namespace

std::string_view to_string(StationStatus s) {
    for (const auto& [v, n] : kStationNames) {
        if (v == s) return n;
    }
    return "Unknown";
}
std::optional<StationStatus> station_status_from_string(std::string_view s) {
    for (const auto& [v, n] : kStationNames) {
        if (n == s) return v;
    }
    return std::nullopt;
}

}  // namespace roomwise::domain
