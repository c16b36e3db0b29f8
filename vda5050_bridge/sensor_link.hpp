#pragma once

#include <memory>
#include <string>

#include "robot_agent/door_sensing.hpp"

namespace grpc {
class Channel;
}

namespace roomwise::vda5050 {

/// The building's door contact sensors as one measurement source: a RobotLink stream under
/// `robot_id` that only sends TaskFeedback with measurements (never a TaskRequest), so the
/// readings go through the server's measurement validation like a robot's. add() is called
/// from the MQTT thread; run() blocks until common::Shutdown is requested.
class SensorLink {
public:
    SensorLink(std::string robot_id, std::shared_ptr<grpc::Channel> server);
    ~SensorLink();
    SensorLink(const SensorLink&) = delete;
    SensorLink& operator=(const SensorLink&) = delete;

    /// A reading at wall time observation.measured_at (mapped to the server's time here).
    void add(agent::DoorObservation observation);
    void run();

private:
    class Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace roomwise::vda5050
