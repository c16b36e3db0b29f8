#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "domain/geometry.hpp"
#include "common/server_connection.hpp"
#include "robot_agent/robot_core.hpp"

namespace grpc {
class Channel;
}

namespace roomwise::agent {

/// How one robot talks to the server and the simulator.
struct SessionConfig {
    std::chrono::milliseconds tick{50};             ///< wall time per control step
    std::chrono::milliseconds state_every{1000};    ///< RobotState (lease renewal), wall
    std::chrono::milliseconds welcome_timeout{10000};
    std::chrono::milliseconds request_timeout{10000};  ///< resend an unanswered TaskRequest
    std::chrono::milliseconds backoff_initial{200};
    std::chrono::milliseconds backoff_max{5000};
    std::string agent_version = "roomwise-agent 0.1.0";
};

/// The gRPC adapter of one robot: the RobotLink stream to the server (with reconnects), the
/// door broadcast and the charging calls to the simulator, around a RobotCore. run() blocks
/// until common::Shutdown is requested.
class RobotSession {
public:
    RobotSession(SessionConfig session, RobotConfig robot, domain::Pose2 start, double battery_pct,
                 std::shared_ptr<grpc::Channel> server, std::shared_ptr<grpc::Channel> sim);
    ~RobotSession();
    RobotSession(const RobotSession&) = delete;
    RobotSession& operator=(const RobotSession&) = delete;

    void run();

private:
    class Impl;
    std::unique_ptr<Impl> impl_;
};

/// A channel with the robot's keepalive (ping 20 s, timeout 10 s, without calls) and fast
/// reconnects; `own_connection` keeps it off the shared subchannel pool (one TCP connection per
/// simulated robot). `connection`: TLS files and token for the server (plaintext when empty);
/// an error names the unreadable file.
[[nodiscard]] absl::StatusOr<std::shared_ptr<grpc::Channel>> make_robot_channel(
    const std::string& address, bool own_connection,
    const common::ServerConnection& connection = {});

}  // namespace roomwise::agent
