#include "vda5050_bridge/door_actions.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "absl/strings/numbers.h"
#include "vda5050_bridge/wire_time.hpp"

namespace roomwise::vda5050 {

Action sense_door_action(std::string action_id, int door_id, bool fail_if_closed) {
    return Action{kSenseDoorAction,
                  std::move(action_id),
                  BlockingType::kHard,
                  {{"doorId", door_id}, {"failIfClosed", fail_if_closed}},
                  "sense whether the door is open"};
}

std::optional<int> sensed_door(const Action& action) {
    if (action.action_type != kSenseDoorAction) return std::nullopt;
    const auto* v = action.parameter("doorId");
    if (v == nullptr || !v->is_number()) return std::nullopt;
    const double d = v->get<double>();
    if (!std::isfinite(d) || d < 1 || d > std::numeric_limits<int>::max() || d != std::floor(d))
        return std::nullopt;
    return static_cast<int>(d);
}

bool fails_if_closed(const Action& action) {
    const auto* v = action.parameter("failIfClosed");
    return v == nullptr || !v->is_boolean() || v->get<bool>();
}

Information door_state_info(const agent::DoorObservation& o) {
    return Information{kDoorStateInfo,
                       "door seen while driving",
                       {{"doorId", std::to_string(o.door_id)},
                        {"open", o.open ? "true" : "false"},
                        {"measuredAt", format_wire_time(o.measured_at)}},
                       false};
}

std::vector<agent::DoorObservation> door_observations(const State& state) {
    std::vector<agent::DoorObservation> out;
    for (const auto& info : state.information) {
        if (info.info_type != kDoorStateInfo) continue;
        std::optional<int> door;
        std::optional<bool> open;
        std::optional<domain::Timestamp> at;
        for (const auto& r : info.references) {
            int id = 0;
            if (r.key == "doorId" && absl::SimpleAtoi(r.value, &id) && id > 0) door = id;
            if (r.key == "open" && (r.value == "true" || r.value == "false"))
                open = r.value == "true";
            if (r.key == "measuredAt") at = parse_wire_time(r.value);
        }
        if (door && open && at) out.push_back({*door, *at, *open});
    }
    return out;
}

}  // namespace roomwise::vda5050
