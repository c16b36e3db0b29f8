#pragma once

#include <memory>
#include <string>

#include "robot_agent/door_sensing.hpp"

namespace grpc {
class Channel;
}

namespace roomwise::vda5050 {

/// The building's door contact sensors as one measurement source of their own: readings go to
/// EnvironmentService.ReportDoorStates under the sensor name `sensor` (role sensor with auth
/// on, docs/security.md), batched every 500 ms, each with the id "<door>@<server ms>" so a
/// retry after a lost response stores nothing twice. The server's clock (GetClock) maps the
/// sensors' wall time to the server's. add() is called from the MQTT thread; run() blocks
/// until common::Shutdown is requested, retrying with back-off while the server is away.
class SensorLink {
public:
    SensorLink(std::string sensor, std::shared_ptr<grpc::Channel> server);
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
