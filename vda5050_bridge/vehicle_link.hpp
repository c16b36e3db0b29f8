#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "nlohmann/json.hpp"
#include "vda5050_bridge/message_publisher.hpp"
#include "vda5050_bridge/order_plan.hpp"
#include "vda5050_bridge/topics.hpp"

namespace grpc {
class Channel;
}

namespace roomwise::vda5050 {

/// How the bridge represents one VDA 5050 vehicle to the server.
struct VehicleLinkConfig {
    VehicleId vehicle;
    std::string robot_id;  ///< the vehicle's id at the server
    OrderOptions orders;
    std::chrono::milliseconds tick{50};
    std::chrono::milliseconds state_every{1000};      ///< RobotState to the server (lease renewal)
    std::chrono::milliseconds accept_timeout{10000};  ///< the vehicle must take an order by then
    std::chrono::milliseconds welcome_timeout{10000};
    std::chrono::milliseconds request_timeout{10000};
    std::string bridge_version = "roomwise-vda5050 0.1.0";
};

/// The adapter of one vehicle: its RobotLink stream to the server (open while the vehicle's
/// connection topic says ONLINE) and its VDA 5050 topics through the shared publisher, around
/// an OrderTracker per task. deliver() is called from the MQTT thread with validated messages;
/// run() blocks until common::Shutdown is requested.
class VehicleLink {
public:
    VehicleLink(VehicleLinkConfig config, std::shared_ptr<grpc::Channel> server,
                MessagePublisher& publisher);
    ~VehicleLink();
    VehicleLink(const VehicleLink&) = delete;
    VehicleLink& operator=(const VehicleLink&) = delete;

    /// A schema-valid message the vehicle published on `topic`.
    void deliver(Topic topic, nlohmann::json message);
    void run();

private:
    class Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace roomwise::vda5050
