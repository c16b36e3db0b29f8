#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"
#include "robot_agent/door_sensing.hpp"
#include "vda5050_bridge/message_decoder.hpp"

namespace roomwise::vda5050 {

/// One building door contact sensor on the broker (e.g. Zigbee2MQTT's
/// `zigbee2mqtt/<name>` with `{"contact": true}`): which door it watches, which payload field
/// holds its state and which value of that field means open.
struct DoorSensorMapping {
    std::string topic;
    int door_id = 0;
    std::string field = "contact";
    /// The field's value that means the door is open (a contact sensor: false, the magnet is away).
    nlohmann::json open_when = false;
};

/// Parse the mapping file (YAML, docs/vda5050.md):
///   sensors:
///     - {topic: zigbee2mqtt/door_3, door_id: 3, field: contact, open_when: false}
/// Errors name the entry and the field. `known_doors` (the building's) must contain every door.
[[nodiscard]] absl::StatusOr<std::vector<DoorSensorMapping>> parse_door_sensor_map(
    const std::string& yaml_text, const std::set<int>& known_doors);

/// Turns sensor messages into door observations, de-duplicated: a reading becomes a measurement
/// when the door's state changed or `remeasure_after` passed since the last one (sensors repeat
/// their state with every battery or link-quality report). Pure: time comes in.
class DoorSensorReader {
public:
    DoorSensorReader(std::vector<DoorSensorMapping> mappings, std::chrono::seconds remeasure_after,
                     DecoderLimits limits = {64 * 1024, 8});

    /// The observation of a message on `topic` at `now` (nullopt: a duplicate, or a topic of no
    /// sensor), or a Rejection (not JSON, too deep or large, no such field, a value that is
    /// neither the open value nor of its type).
    [[nodiscard]] std::variant<std::optional<agent::DoorObservation>, Rejection> on_message(
        const std::string& topic, std::string_view payload, domain::Timestamp now);
    [[nodiscard]] std::vector<std::string> topics() const;

private:
    struct Last {
        bool open = false;
        domain::Timestamp at;
    };
    std::map<std::string, DoorSensorMapping> by_topic_;
    std::chrono::seconds remeasure_after_;
    DecoderLimits limits_;
    std::map<std::string, Last> last_;
};

}  // namespace roomwise::vda5050
