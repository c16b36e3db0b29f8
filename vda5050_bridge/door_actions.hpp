#pragma once

#include <optional>
#include <vector>

#include "robot_agent/door_sensing.hpp"
#include "vda5050_bridge/messages.hpp"

namespace roomwise::vda5050 {

/// Roomwise's vendor-specific action at a door node (VDA 5050 allows own actionTypes, section
/// 6.6): sense whether door `doorId` (parameter, integer) is open. FINISHED with
/// resultDescription "open", or, when it is closed and parameter `failIfClosed` is true, FAILED
/// with "closed" (the vehicle then stops: it cannot enter the room). Gather tasks send
/// failIfClosed false: closed is a result, not a failure.
inline constexpr const char* kSenseDoorAction = "roomwise.senseDoor";
/// The information entry (state.information) a vehicle uses to report a door it saw while
/// driving: infoReferences doorId, open ("true"/"false") and measuredAt (ISO 8601).
inline constexpr const char* kDoorStateInfo = "roomwise.doorState";
/// The error a vehicle reports when a senseDoor action found the door closed.
inline constexpr const char* kDoorClosedError = "roomwise.doorClosed";

/// A senseDoor action for `door_id`.
[[nodiscard]] Action sense_door_action(std::string action_id, int door_id, bool fail_if_closed);
/// The door id of a senseDoor action; nullopt for other actions or a missing/invalid doorId.
[[nodiscard]] std::optional<int> sensed_door(const Action& action);
/// Whether a senseDoor action fails on a closed door (default true).
[[nodiscard]] bool fails_if_closed(const Action& action);

/// A doorState information entry.
[[nodiscard]] Information door_state_info(const agent::DoorObservation& observation);
/// The door observations in a state's information entries (malformed entries are skipped).
[[nodiscard]] std::vector<agent::DoorObservation> door_observations(const State& state);

}  // namespace roomwise::vda5050
