#include "security/request_authorizer.hpp"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace roomwise::security {

RequestAuthorizer::RequestAuthorizer(Options options) : options_(options) {}

bool RequestAuthorizer::enabled() const {
    return options_.tokens != nullptr || options_.client_certificates;
}

absl::StatusOr<std::optional<Principal>> RequestAuthorizer::authenticate(const Request& r) const {
    if (!enabled()) return std::optional<Principal>();
    if (r.authorization) {
        const auto token = bearer_token(*r.authorization);
        if (!token) {
            return absl::UnauthenticatedError("the authorization value must be 'Bearer <token>'");
        }
        auto principal = options_.tokens != nullptr ? options_.tokens->find(*token) : std::nullopt;
        if (!principal) return absl::UnauthenticatedError("the bearer token is not valid");
        return principal;
    }
    if (r.certificate && options_.client_certificates) return r.certificate;
    if (r.resource == method::kRobotLinkConnect && options_.client_certificates) {
        return absl::UnauthenticatedError(
            "robot streams need a client certificate signed by the server's client CA");
    }
    return absl::UnauthenticatedError(
        "credentials are missing: send 'authorization: Bearer <token>'");
}

RequestAuthorizer::Verdict RequestAuthorizer::decide(const Request& r) const {
    Verdict v;
    const auto rule = find_rule(r.resource);
    if (!rule) {
        v.status = absl::PermissionDeniedError(
            absl::StrCat("no access rule for '", std::string(r.resource), "'"));
        return v;
    }
    auto who = authenticate(r);
    // Rate first, so that guessing tokens is limited like any other request (per address).
    if (rule->rate_limited && options_.limiter != nullptr) {
        const std::string key =
            who.ok() && who->has_value()
                ? absl::StrCat((*who)->from_certificate ? "cert:" : "token:", (*who)->name)
                : absl::StrCat("address:", r.client_address);
        const auto d = options_.limiter->check(key, r.now);
        if (!d.allowed) {
            const auto& o = options_.limiter->options();
            v.retry_after = d.retry_after;
            v.status = absl::ResourceExhaustedError(absl::StrCat(
                "rate limit exceeded for ", key, " (", o.rate_per_s, " requests/s, burst ", o.burst,
                "); retry after ", std::ceil(d.retry_after.count() * 1000) / 1000, " s"));
            return v;
        }
    }
    if (!who.ok()) {
        v.status = who.status();
        return v;
    }
    v.principal = *who;
    if (!v.principal) return v;  // auth off
    const auto& p = *v.principal;
    if (r.resource == method::kRobotLinkConnect && options_.client_certificates &&
        !p.from_certificate) {
        v.status = absl::UnauthenticatedError(absl::StrCat(
            "robot streams need a client certificate signed by the server's client CA (got the "
            "token of '",
            p.name, "')"));
        return v;
    }
    if (!allows(p.role, r.resource)) {
        v.status = absl::PermissionDeniedError(
            absl::StrCat("'", p.name, "' (role ", std::string(to_string(p.role)), ") may not call ",
                         std::string(r.resource)));
    }
    return v;
}

absl::Status RequestAuthorizer::check_robot_id(const Request& r, std::string_view robot_id) const {
    auto who = authenticate(r);
    if (!who.ok()) return who.status();
    if (!who->has_value()) return absl::OkStatus();  // auth off
    const auto& p = **who;
    if (may_act_as_robot(p, robot_id)) return absl::OkStatus();
    return absl::PermissionDeniedError(
        absl::StrCat("robot id '", std::string(robot_id), "' does not match the stream's ",
                     p.from_certificate ? "client certificate" : "token", " ('", p.name, "')"));
}

absl::Status RequestAuthorizer::check_sensor(const Request& r, std::string_view sensor) const {
    auto who = authenticate(r);
    if (!who.ok()) return who.status();
    if (!who->has_value()) return absl::OkStatus();  // auth off
    const auto& p = **who;
    if (may_report_as_sensor(p, sensor)) return absl::OkStatus();
    return absl::PermissionDeniedError(absl::StrCat("sensor '", std::string(sensor),
                                                    "' does not match the caller's token ('",
                                                    p.name, "')"));
}

}  // namespace roomwise::security
