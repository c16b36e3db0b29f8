#pragma once

#include <memory>

#include "absl/status/status.h"
#include "app/config.hpp"

namespace roomwise::app {

/// The whole server: database (embedded or external), migrations, building, planner, allocator,
/// gRPC services, REST gateway and dashboard, lease reaper and health. Built by `start`, stopped
/// by `stop` (or the destructor) in reverse order.
class ServerApp {
public:
    static absl::StatusOr<std::unique_ptr<ServerApp>> start(const Config& config);
    ~ServerApp();
    ServerApp(const ServerApp&) = delete;
    ServerApp& operator=(const ServerApp&) = delete;

    void stop();
    /// Port the gRPC server bound (useful with port 0).
    [[nodiscard]] int grpc_port() const;
    [[nodiscard]] int http_port() const;

    struct Parts;

private:
    explicit ServerApp(std::unique_ptr<Parts> parts);
    std::unique_ptr<Parts> parts_;
};

}  // namespace roomwise::app
