#pragma once

#include "roomwise/v1/robot_link.pb.h"
#include "vda5050_bridge/messages.hpp"

namespace roomwise::vda5050 {

/// The vehicle's factsheet as the bridge forwards it on the RobotLink stream (Hello.factsheet,
/// RobotMessage.factsheet): protocol "VDA 5050" and the message's version, the names, kinematic
/// and class, max speed and load when given, localization and navigation types and the action
/// types. received_at is left to the server.
[[nodiscard]] v1::RobotFactsheet to_proto(const Factsheet& f);

}  // namespace roomwise::vda5050
