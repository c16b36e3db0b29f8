#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace roomwise::security {

/// What a caller is: a user who reads (viewer), a user who also acts (operator), a robot, or a
/// fixed door sensor (or the gateway of a building's door contacts) that reports door states.
enum class Role { kViewer, kOperator, kRobot, kSensor };

/// "viewer", "operator", "robot", "sensor".
[[nodiscard]] std::string_view to_string(Role role);
[[nodiscard]] std::optional<Role> parse_role(std::string_view text);

/// An authenticated caller: from a bearer token (name and role of its entry in the tokens
/// file) or from a robot's client certificate (role robot, named by its common name).
struct Principal {
    std::string name;
    Role role = Role::kViewer;
    /// The robot ids this principal may use on RobotLink (Hello.robot_id). An entry ending in
    /// '*' is a prefix ("robot-*"). Certificates: the common name and every subject
    /// alternative name; robot tokens: their name unless the tokens file lists robot_ids.
    std::vector<std::string> robot_ids;
    bool from_certificate = false;
};

/// One row of the access policy: a gRPC method (or an HTTP resource outside the REST
/// gateway) and the roles allowed to call it.
struct AccessRule {
    std::string_view resource;  ///< "/roomwise.v1.TaskService/SubmitTask" or "GET /events"
    bool viewer = false;
    bool operator_ = false;
    bool robot = false;
    bool sensor = false;
    /// Counted against the caller's request rate (robot streams are bounded by the stream
    /// limit instead: one stream carries many messages).
    bool rate_limited = true;
};

/// The whole policy, one row per method of RobotLink, TaskService, EnvironmentService and
/// WeightsService, plus the dashboard's HTTP resources. gRPC health and reflection are not
/// listed: they are open (docs/security.md).
[[nodiscard]] const std::vector<AccessRule>& access_rules();

/// The rule of `resource`; nullopt for a resource the policy does not know (deny it).
[[nodiscard]] std::optional<AccessRule> find_rule(std::string_view resource);

/// Whether `role` may call `resource`. Unknown resources are denied to everyone.
[[nodiscard]] bool allows(Role role, std::string_view resource);

/// Whether `principal` may say it is robot `robot_id` (exact match, or a '*' prefix entry).
[[nodiscard]] bool may_act_as_robot(const Principal& principal, std::string_view robot_id);

/// Whether `principal` may report door states as sensor `sensor`: a sensor only under its own
/// name; an operator under any name (e.g. when replaying a sensor's readings by hand).
[[nodiscard]] bool may_report_as_sensor(const Principal& principal, std::string_view sensor);

/// Fully-qualified method names, for the adapters and the tests.
namespace method {
inline constexpr std::string_view kRobotLinkConnect = "/roomwise.v1.RobotLink/Connect";
inline constexpr std::string_view kReportDoorStates =
    "/roomwise.v1.EnvironmentService/ReportDoorStates";
}  // namespace method

/// HTTP resources outside the REST gateway that need a viewer (the dashboard's live data).
namespace http_resource {
inline constexpr std::string_view kEvents = "GET /events";
inline constexpr std::string_view kTruth = "GET /truth.json";
}  // namespace http_resource

}  // namespace roomwise::security
