#include "gateway/http_guard.hpp"

#include <cmath>

#include "domain/clock.hpp"

namespace roomwise::gateway {

std::optional<HttpResponse> admit_http(const security::RequestAuthorizer& authorizer,
                                       const HttpRequest& request, std::string_view resource) {
    security::RequestAuthorizer::Request r;
    r.resource = resource;
    if (auto it = request.headers.find("authorization"); it != request.headers.end()) {
        r.authorization = it->second;
    } else if (auto q = request.query.find("token"); q != request.query.end()) {
        r.authorization = "Bearer " + q->second;
    }
    r.client_address = "http:" + request.remote_address;
    r.now = domain::steady_now();
    const auto verdict = authorizer.decide(r);
    if (verdict.status.ok()) return std::nullopt;
    const auto retry_s = static_cast<long>(std::ceil(verdict.retry_after.count()));
    return call_error_response(static_cast<int>(verdict.status.code()),
                               std::string(verdict.status.message()),
                               std::to_string(std::max(1L, retry_s)));
}

}  // namespace roomwise::gateway
