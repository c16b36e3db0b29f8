#pragma once

#include <optional>
#include <string>
#include <vector>

#include "domain/time.hpp"

namespace roomwise::domain {

/// What a robot says it is: the fields of a VDA 5050 factsheet (section 6.15) the server keeps
/// and shows on the robot (GET /v1/robots). Roomwise's own agent sends none.
struct RobotFactsheet {
    std::string protocol;          ///< the robot's protocol, e.g. "VDA 5050"
    std::string protocol_version;  ///< e.g. "2.1.0"
    std::string manufacturer;
    std::string serial_number;
    std::string series_name;
    std::string series_description;
    std::string agv_kinematic;  ///< DIFF, OMNI, THREEWHEEL
    std::string agv_class;      ///< FORKLIFT, CONVEYOR, TUGGER, CARRIER
    std::optional<double> max_speed_mps;  ///< finite, >= 0; nullopt: not given
    std::optional<double> max_load_kg;    ///< finite, >= 0; nullopt: not given
    std::vector<std::string> localization_types;
    std::vector<std::string> navigation_types;
    std::vector<std::string> supported_actions;  ///< action types, in the factsheet's order
    Timestamp received_at{};  ///< server time the server last received it

    bool operator==(const RobotFactsheet&) const = default;
};

}  // namespace roomwise::domain
