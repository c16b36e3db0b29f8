#pragma once

#include <grpcpp/server_context.h>

#include <string>
#include <string_view>

#include "security/request_authorizer.hpp"

namespace roomwise::api {

/// The gRPC adapter of security::RequestAuthorizer: reads the `authorization` metadata, the
/// peer's verified client certificate and its address from a ServerContext, asks the
/// authorizer, and turns its verdict into a grpc::Status (RESOURCE_EXHAUSTED carries the
/// trailing metadata `retry-after` in whole seconds and `retry-after-ms`).
class RequestGuard {
public:
    /// `gateway_secret`: the value of `x-roomwise-gateway` that marks calls of the in-process
    /// REST gateway, whose `x-roomwise-client-address` (the HTTP client's address) is then the
    /// rate-limit key instead of the in-process peer. Empty: forwarded addresses are ignored.
    RequestGuard(const security::RequestAuthorizer& authorizer, std::string gateway_secret);

    /// Authenticates, authorises and rate-limits one call of `method`
    /// ("/roomwise.v1.TaskService/SubmitTask").
    grpc::Status check(grpc::ServerContext& ctx, std::string_view method) const;

    /// Whether the caller of a RobotLink stream may say it is `robot_id` (Hello).
    [[nodiscard]] grpc::Status check_robot_id(const grpc::ServerContext& ctx,
                                              const std::string& robot_id) const;

    /// Whether the caller of ReportDoorStates may report as sensor `sensor`.
    [[nodiscard]] grpc::Status check_sensor(const grpc::ServerContext& ctx,
                                            const std::string& sensor) const;

    [[nodiscard]] const security::RequestAuthorizer& authorizer() const { return authorizer_; }

private:
    [[nodiscard]] security::RequestAuthorizer::Request request_of(const grpc::ServerContext& ctx,
                                                                  std::string_view method) const;

    const security::RequestAuthorizer& authorizer_;
    std::string gateway_secret_;
};

/// "ipv4:127.0.0.1:5000" -> "ipv4:127.0.0.1", "ipv6:[::1]:5000" -> "ipv6:[::1]": a peer
/// without its port, so one client's connections share a rate limit.
[[nodiscard]] std::string peer_address(std::string_view peer);

}  // namespace roomwise::api
