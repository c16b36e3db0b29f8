#include "security/request_authorizer.hpp"

#include <gtest/gtest.h>

namespace roomwise::security {
namespace {

const TokenBucket::Instant t0{std::chrono::seconds(50)};
constexpr std::string_view kSubmit = "/roomwise.v1.TaskService/SubmitTask";
constexpr std::string_view kList = "/roomwise.v1.TaskService/ListTasks";

TokenStore tokens() {
    auto s = TokenStore::parse(
        "tokens:\n"
        "  - {name: alice, role: operator, token: operator-token-000000}\n"
        "  - {name: vic, role: viewer, token: viewer-token-0000000}\n"
        "  - {name: r1, role: robot, token: robot-token-00000000}\n"
        "  - {name: contacts-east, role: sensor, token: sensor-token-0000000}\n",
        "test");
    EXPECT_TRUE(s.ok()) << s.status();
    return *std::move(s);
}

RequestAuthorizer::Request req(std::string_view resource, std::optional<std::string> auth = {}) {
    RequestAuthorizer::Request r;
    r.resource = resource;
    r.authorization = std::move(auth);
    r.client_address = "ipv4:10.0.0.1";
    r.now = t0;
    return r;
}

TEST(RequestAuthorizer, OffAllowsEverythingButStillLimitsRates) {
    RateLimiter limiter({1.0, 2.0, 10});
    RequestAuthorizer a({nullptr, false, &limiter});
    EXPECT_FALSE(a.enabled());
    EXPECT_TRUE(a.decide(req(kSubmit)).status.ok());
    EXPECT_TRUE(a.decide(req(kSubmit)).status.ok());
    const auto v = a.decide(req(kList));
    EXPECT_EQ(v.status.code(), absl::StatusCode::kResourceExhausted);
    EXPECT_NEAR(v.retry_after.count(), 1.0, 1e-9);
    EXPECT_NE(v.status.message().find("address:ipv4:10.0.0.1"), std::string_view::npos);
    // Robot streams are not counted.
    EXPECT_TRUE(a.decide(req(method::kRobotLinkConnect)).status.ok());
    EXPECT_TRUE(a.check_robot_id(req(method::kRobotLinkConnect), "anyone").ok());
}

TEST(RequestAuthorizer, TokensAndRoles) {
    auto store = tokens();
    RequestAuthorizer a({&store, false, nullptr});
    EXPECT_TRUE(a.enabled());
    EXPECT_EQ(a.decide(req(kList)).status.code(), absl::StatusCode::kUnauthenticated);
    EXPECT_EQ(a.decide(req(kList, "Bearer wrong-token")).status.code(),
              absl::StatusCode::kUnauthenticated);
    EXPECT_EQ(a.decide(req(kList, "Basic dmljOng=")).status.code(),
              absl::StatusCode::kUnauthenticated);

    const auto viewer_list = a.decide(req(kList, "Bearer viewer-token-0000000"));
    EXPECT_TRUE(viewer_list.status.ok()) << viewer_list.status;
    ASSERT_TRUE(viewer_list.principal);
    EXPECT_EQ(viewer_list.principal->name, "vic");
    const auto viewer_submit = a.decide(req(kSubmit, "Bearer viewer-token-0000000"));
    EXPECT_EQ(viewer_submit.status.code(), absl::StatusCode::kPermissionDenied);
    EXPECT_EQ(viewer_submit.status.message(),
              "'vic' (role viewer) may not call /roomwise.v1.TaskService/SubmitTask");

    EXPECT_TRUE(a.decide(req(kSubmit, "Bearer operator-token-000000")).status.ok());
    EXPECT_EQ(a.decide(req(kList, "Bearer robot-token-00000000")).status.code(),
              absl::StatusCode::kPermissionDenied);
    EXPECT_TRUE(
        a.decide(req(method::kRobotLinkConnect, "Bearer robot-token-00000000")).status.ok());
    EXPECT_EQ(
        a.decide(req(method::kRobotLinkConnect, "Bearer operator-token-000000")).status.code(),
        absl::StatusCode::kPermissionDenied);
    EXPECT_EQ(a.decide(req("/roomwise.v1.TaskService/Unknown", "Bearer operator-token-000000"))
                  .status.code(),
              absl::StatusCode::kPermissionDenied);

    // A robot token speaks for the robot of its name only.
    auto stream = req(method::kRobotLinkConnect, "Bearer robot-token-00000000");
    EXPECT_TRUE(a.check_robot_id(stream, "r1").ok());
    EXPECT_EQ(a.check_robot_id(stream, "r2").code(), absl::StatusCode::kPermissionDenied);
}

// Issue 16 item 5: fixed door sensors have a role of their own and report under their own name.
TEST(RequestAuthorizer, ASensorTokenReportsDoorStatesUnderItsOwnNameOnly) {
    auto store = tokens();
    RequestAuthorizer a({&store, false, nullptr});
    const auto report = req(method::kReportDoorStates, "Bearer sensor-token-0000000");
    EXPECT_TRUE(a.decide(report).status.ok()) << a.decide(report).status;
    EXPECT_TRUE(a.check_sensor(report, "contacts-east").ok());
    const auto other = a.check_sensor(report, "contacts-west");
    EXPECT_EQ(other.code(), absl::StatusCode::kPermissionDenied);
    EXPECT_EQ(other.message(),
              "sensor 'contacts-west' does not match the caller's token ('contacts-east')");
    EXPECT_EQ(a.decide(req(kSubmit, "Bearer sensor-token-0000000")).status.code(),
              absl::StatusCode::kPermissionDenied);
    EXPECT_EQ(a.decide(req(method::kReportDoorStates, "Bearer robot-token-00000000")).status.code(),
              absl::StatusCode::kPermissionDenied);
    // An operator may report for any sensor (replaying a sensor's log by hand).
    EXPECT_TRUE(
        a.check_sensor(req(method::kReportDoorStates, "Bearer operator-token-000000"), "any").ok());
}

TEST(RequestAuthorizer, ClientCertificatesForRobotStreams) {
    auto store = tokens();
    RequestAuthorizer a({&store, true, nullptr});
    Principal cert{"robot-a", Role::kRobot, {"robot-a"}, true};

    auto with_cert = req(method::kRobotLinkConnect);
    with_cert.certificate = cert;
    EXPECT_TRUE(a.decide(with_cert).status.ok());
    EXPECT_TRUE(a.check_robot_id(with_cert, "robot-a").ok());
    const auto as_b = a.check_robot_id(with_cert, "robot-b");
    EXPECT_EQ(as_b.code(), absl::StatusCode::kPermissionDenied);
    EXPECT_EQ(as_b.message(),
              "robot id 'robot-b' does not match the stream's client certificate ('robot-a')");

    // No certificate: refused, even with a robot token.
    EXPECT_EQ(a.decide(req(method::kRobotLinkConnect)).status.code(),
              absl::StatusCode::kUnauthenticated);
    EXPECT_EQ(a.decide(req(method::kRobotLinkConnect, "Bearer robot-token-00000000")).status.code(),
              absl::StatusCode::kUnauthenticated);

    // A robot's certificate reaches the map, not the user API.
    auto building = req("/roomwise.v1.EnvironmentService/GetBuilding");
    building.certificate = cert;
    EXPECT_TRUE(a.decide(building).status.ok());
    auto list = req(kList);
    list.certificate = cert;
    EXPECT_EQ(a.decide(list).status.code(), absl::StatusCode::kPermissionDenied);
}

TEST(RequestAuthorizer, RateIsPerPrincipalAndGuessesCountPerAddress) {
    auto store = tokens();
    RateLimiter limiter({1.0, 1.0, 10});
    RequestAuthorizer a({&store, false, &limiter});
    EXPECT_TRUE(a.decide(req(kList, "Bearer viewer-token-0000000")).status.ok());
    EXPECT_EQ(a.decide(req(kList, "Bearer viewer-token-0000000")).status.code(),
              absl::StatusCode::kResourceExhausted);
    EXPECT_TRUE(a.decide(req(kList, "Bearer operator-token-000000")).status.ok());
    // Wrong tokens from one address: the first is refused as unauthenticated, the next as
    // too many.
    EXPECT_EQ(a.decide(req(kList, "Bearer guess-1")).status.code(),
              absl::StatusCode::kUnauthenticated);
    EXPECT_EQ(a.decide(req(kList, "Bearer guess-2")).status.code(),
              absl::StatusCode::kResourceExhausted);
}

}  // namespace
}  // namespace roomwise::security
