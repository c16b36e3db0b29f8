#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "domain/building.hpp"
#include "domain/task.hpp"
#include "domain/time.hpp"

namespace roomwise::domain {

/// One measurement result (thesis tables 3.3 and 4.1): a door seen open or closed.
struct Measurement {
    std::int64_t id = 0;  ///< assigned when stored; 0 before
    DoorId door_id = 0;
    std::optional<RobotId> robot_id;  ///< the robot that relayed it; nullopt: a fixed sensor
    Timestamp measured_at{};          ///< when the sensor saw the door
    bool open = false;
    std::optional<Timestamp> received_at;  ///< when the server stored it; set by the repository
    /// Where a measurement not relayed by a robot came from: an import's source name, or
    /// "sensor:<name>" for a fixed door sensor (services::kSensorSourcePrefix); nullopt: a robot.
    std::optional<std::string> source;
};

}  // namespace roomwise::domain
