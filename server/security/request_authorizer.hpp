#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "security/access_policy.hpp"
#include "security/rate_limiter.hpp"
#include "security/token_store.hpp"

namespace roomwise::security {

/// Decides one request: who is calling (bearer token or robot certificate), whether their role
/// may call the resource (access_policy), and whether they are within their request rate. The
/// gRPC services and the HTTP-only resources both ask it, through thin adapters.
class RequestAuthorizer {
public:
    struct Options {
        /// The tokens file; nullptr: no tokens are configured.
        const TokenStore* tokens = nullptr;
        /// A client CA is configured: robot streams need a verified client certificate.
        bool client_certificates = false;
        /// nullptr: no rate limit.
        RateLimiter* limiter = nullptr;
    };

    /// What the transport knows about one request.
    struct Request {
        std::string_view resource;  ///< a method or HTTP resource of access_rules()
        /// The `authorization` metadata / header value, if any.
        std::optional<std::string> authorization;
        /// The robot named by a verified client certificate, if one was presented.
        std::optional<Principal> certificate;
        /// The peer's address without port ("ipv4:10.0.0.7"): the rate-limit key of a caller
        /// without credentials.
        std::string client_address;
        TokenBucket::Instant now;
    };

    struct Verdict {
        /// OK, UNAUTHENTICATED, PERMISSION_DENIED or RESOURCE_EXHAUSTED; the message says why.
        absl::Status status;
        /// The authenticated caller (nullopt when auth is off or failed).
        std::optional<Principal> principal;
        /// With RESOURCE_EXHAUSTED: when a request would be allowed again.
        std::chrono::duration<double> retry_after{0};
    };

    explicit RequestAuthorizer(Options options);

    /// Authentication is on: a tokens file or a client CA is configured. Off, every caller may
    /// call everything (the server then listens on loopback only, see ServerApp).
    [[nodiscard]] bool enabled() const;

    [[nodiscard]] Verdict decide(const Request& request) const;

    /// Whether the caller of a RobotLink stream (`request`, as for decide) may say it is
    /// `robot_id`: OK, or PERMISSION_DENIED naming both identities.
    [[nodiscard]] absl::Status check_robot_id(const Request& request,
                                              std::string_view robot_id) const;

    /// Whether the caller of ReportDoorStates may report as sensor `sensor`
    /// (may_report_as_sensor): OK, or PERMISSION_DENIED naming both.
    [[nodiscard]] absl::Status check_sensor(const Request& request, std::string_view sensor) const;

private:
    /// The caller, nullopt with auth off; an UNAUTHENTICATED status when credentials are
    /// missing or wrong.
    [[nodiscard]] absl::StatusOr<std::optional<Principal>> authenticate(const Request& r) const;

    Options options_;
};

}  // namespace roomwise::security
