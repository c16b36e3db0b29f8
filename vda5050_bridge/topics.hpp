#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "vda5050_bridge/vehicle_id.hpp"

namespace roomwise::vda5050 {

/// The six VDA 5050 topics of a vehicle.
enum class Topic { kOrder, kInstantActions, kState, kVisualization, kConnection, kFactsheet };

/// How a topic is published: the spec's QoS (section 6.2: 0 for all but connection, which is 1)
/// and retained flag (connection and factsheet are retained, sections 6.14 and 6.15).
struct TopicRules {
    int qos = 0;
    bool retained = false;
};

/// The last topic level: "order", "instantActions", ...
[[nodiscard]] const char* topic_suffix(Topic t);
[[nodiscard]] TopicRules topic_rules(Topic t);
/// `<interfaceName>/<majorVersion>/<manufacturer>/<serialNumber>/<topic>`.
[[nodiscard]] std::string topic_name(const VehicleId& vehicle, Topic t);

/// A topic split back into vehicle and topic; nullopt for anything else (wrong major version,
/// unknown last level, wrong number of levels).
struct ParsedTopic {
    VehicleId vehicle;
    Topic topic = Topic::kState;
};
[[nodiscard]] std::optional<ParsedTopic> parse_topic(std::string_view name);

/// A topic level must be non-empty and free of MQTT's '/', '+', '#' (and NUL); the error names
/// the field and its value.
[[nodiscard]] absl::Status check_topic_level(std::string_view field, std::string_view value);

}  // namespace roomwise::vda5050
