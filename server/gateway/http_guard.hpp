#pragma once

#include <optional>
#include <string_view>

#include "gateway/gateway.hpp"
#include "security/request_authorizer.hpp"

namespace roomwise::gateway {

/// The HTTP adapter of security::RequestAuthorizer for the resources outside the REST gateway
/// (the dashboard's /events and /truth.json; the REST routes are checked on the gRPC side).
/// Credentials: the `Authorization: Bearer` header, or a `token` query parameter for clients
/// that cannot set headers (a browser's EventSource). Returns nullopt to admit, or the refusal
/// (401 with WWW-Authenticate, 403, 429 with Retry-After) as an AIP-193 error.
[[nodiscard]] std::optional<HttpResponse> admit_http(const security::RequestAuthorizer& authorizer,
                                                     const HttpRequest& request,
                                                     std::string_view resource);

}  // namespace roomwise::gateway
