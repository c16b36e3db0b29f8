#include "api/request_guard.hpp"

#include <grpc/grpc_security_constants.h>
#include <grpcpp/security/auth_context.h>
#include <openssl/crypto.h>

#include <algorithm>
#include <cmath>

#include "api/convert.hpp"
#include "domain/clock.hpp"

namespace roomwise::api {
namespace {

std::optional<std::string> metadata(const grpc::ServerContext& ctx, std::string_view key) {
    const auto& md = ctx.client_metadata();
    auto it = md.find(grpc::string_ref(key.data(), key.size()));
    if (it == md.end()) return std::nullopt;
    return std::string(it->second.data(), it->second.size());
}

/// The robot named by a verified client certificate: the common name, plus every subject
/// alternative name as an id it may use. gRPC verified the chain against the client CA
/// (GRPC_SSL_REQUEST_CLIENT_CERTIFICATE_AND_VERIFY); without a certificate there is no CN.
std::optional<security::Principal> certificate_of(const grpc::ServerContext& ctx) {
    const auto auth = ctx.auth_context();
    if (!auth || !auth->IsPeerAuthenticated()) return std::nullopt;
    const auto type = auth->FindPropertyValues(GRPC_TRANSPORT_SECURITY_TYPE_PROPERTY_NAME);
    if (type.empty() || type.front() != GRPC_SSL_TRANSPORT_SECURITY_TYPE) return std::nullopt;
    security::Principal p;
    p.role = security::Role::kRobot;
    p.from_certificate = true;
    auto add = [&p](const grpc::string_ref& v) {
        std::string id(v.data(), v.size());
        if (!id.empty() &&
            std::find(p.robot_ids.begin(), p.robot_ids.end(), id) == p.robot_ids.end()) {
            p.robot_ids.push_back(std::move(id));
        }
    };
    for (const auto& cn : auth->FindPropertyValues(GRPC_X509_CN_PROPERTY_NAME)) {
        if (p.name.empty()) p.name.assign(cn.data(), cn.size());
        add(cn);
    }
    for (const char* prop :
         {GRPC_X509_SAN_PROPERTY_NAME, GRPC_PEER_DNS_PROPERTY_NAME, GRPC_PEER_URI_PROPERTY_NAME}) {
        for (const auto& v : auth->FindPropertyValues(prop)) add(v);
    }
    if (p.name.empty() && !p.robot_ids.empty()) p.name = p.robot_ids.front();
    if (p.name.empty()) return std::nullopt;
    return p;
}

}  // namespace

std::string peer_address(std::string_view peer) {
    if (auto bracket = peer.rfind(']'); bracket != std::string_view::npos) {
        return std::string(peer.substr(0, bracket + 1));
    }
    const auto first = peer.find(':');
    const auto last = peer.rfind(':');
    if (first != std::string_view::npos && last != first) return std::string(peer.substr(0, last));
    return std::string(peer);
}

RequestGuard::RequestGuard(const security::RequestAuthorizer& authorizer,
                           std::string gateway_secret)
    : authorizer_(authorizer), gateway_secret_(std::move(gateway_secret)) {}

security::RequestAuthorizer::Request RequestGuard::request_of(const grpc::ServerContext& ctx,
                                                              std::string_view method) const {
    security::RequestAuthorizer::Request r;
    r.resource = method;
    r.authorization = metadata(ctx, "authorization");
    r.certificate = certificate_of(ctx);
    r.client_address = peer_address(ctx.peer());
    r.now = domain::steady_now();
    if (!gateway_secret_.empty()) {
        const auto secret = metadata(ctx, "x-roomwise-gateway");
        const auto forwarded = metadata(ctx, "x-roomwise-client-address");
        if (secret && forwarded && secret->size() == gateway_secret_.size() &&
            CRYPTO_memcmp(secret->data(), gateway_secret_.data(), secret->size()) == 0) {
            r.client_address = "http:" + *forwarded;
        }
    }
    return r;
}

grpc::Status RequestGuard::check(grpc::ServerContext& ctx, std::string_view method) const {
    const auto verdict = authorizer_.decide(request_of(ctx, method));
    if (verdict.status.code() == absl::StatusCode::kResourceExhausted) {
        const double s = verdict.retry_after.count();
        ctx.AddTrailingMetadata("retry-after",
                                std::to_string(std::max(1L, static_cast<long>(std::ceil(s)))));
        ctx.AddTrailingMetadata("retry-after-ms",
                                std::to_string(static_cast<long>(std::ceil(s * 1000))));
    }
    return to_grpc(verdict.status);
}

grpc::Status RequestGuard::check_robot_id(const grpc::ServerContext& ctx,
                                          const std::string& robot_id) const {
    return to_grpc(
        authorizer_.check_robot_id(request_of(ctx, security::method::kRobotLinkConnect), robot_id));
}

grpc::Status RequestGuard::check_sensor(const grpc::ServerContext& ctx,
                                        const std::string& sensor) const {
    return to_grpc(
        authorizer_.check_sensor(request_of(ctx, security::method::kReportDoorStates), sensor));
}

}  // namespace roomwise::api
