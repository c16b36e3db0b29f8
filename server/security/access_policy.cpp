#include "security/access_policy.hpp"

#include <algorithm>

namespace roomwise::security {
namespace {

// The role table (docs/security.md shows the same). viewer: read-only methods; operator:
// everything in the user API; robot: its stream plus the map and the clock it needs to drive;
// sensor: reporting door states plus the doors, the map and the clock.
// clang-format off
// columns:                                                     viewer operator robot  sensor limited
const std::vector<AccessRule> kRules = {
    {"/roomwise.v1.RobotLink/Connect",                          false, false,   true,  false, false},
    {"/roomwise.v1.TaskService/SubmitTask",                     false, true,    false, false, true},
    {"/roomwise.v1.TaskService/SubmitChain",                    false, true,    false, false, true},
    {"/roomwise.v1.TaskService/GetTask",                        true,  true,    false, false, true},
    {"/roomwise.v1.TaskService/ListTasks",                      true,  true,    false, false, true},
    {"/roomwise.v1.TaskService/CancelTask",                     false, true,    false, false, true},
    {"/roomwise.v1.EnvironmentService/ListRooms",               true,  true,    false, false, true},
    {"/roomwise.v1.EnvironmentService/ListDoors",               true,  true,    false, true,  true},
    {"/roomwise.v1.EnvironmentService/ListOpenPossibilities",   true,  true,    false, false, true},
    {"/roomwise.v1.EnvironmentService/ListDoorPredictions",     true,  true,    false, false, true},
    {"/roomwise.v1.EnvironmentService/ListMeasurements",        true,  true,    false, false, true},
    {"/roomwise.v1.EnvironmentService/ImportMeasurements",      false, true,    false, false, true},
    {"/roomwise.v1.EnvironmentService/ReportDoorStates",        false, true,    false, true,  true},
    {"/roomwise.v1.EnvironmentService/ListChargingStations",    true,  true,    false, false, true},
    {"/roomwise.v1.EnvironmentService/UpdateChargingStation",   false, true,    false, false, true},
    {"/roomwise.v1.EnvironmentService/ListRobots",              true,  true,    false, false, true},
    {"/roomwise.v1.EnvironmentService/GetClock",                true,  true,    true,  true,  true},
    {"/roomwise.v1.EnvironmentService/GetBuilding",             true,  true,    true,  true,  true},
    {"/roomwise.v1.WeightsService/GetWeights",                  true,  true,    false, false, true},
    {"/roomwise.v1.WeightsService/UpdateWeights",               false, true,    false, false, true},
    {"GET /events",                                             true,  true,    false, false, false},
    {"GET /truth.json",                                         true,  true,    false, false, true},
};
// clang-format on

}  // namespace

std::string_view to_string(Role role) {
    switch (role) {
        case Role::kViewer:
            return "viewer";
        case Role::kOperator:
            return "operator";
        case Role::kRobot:
            return "robot";
        case Role::kSensor:
            return "sensor";
    }
    return "unknown";
}

std::optional<Role> parse_role(std::string_view text) {
    if (text == "viewer") return Role::kViewer;
    if (text == "operator") return Role::kOperator;
    if (text == "robot") return Role::kRobot;
    if (text == "sensor") return Role::kSensor;
    return std::nullopt;
}

const std::vector<AccessRule>& access_rules() { return kRules; }

std::optional<AccessRule> find_rule(std::string_view resource) {
    auto it = std::find_if(kRules.begin(), kRules.end(),
                           [&](const AccessRule& r) { return r.resource == resource; });
    if (it == kRules.end()) return std::nullopt;
    return *it;
}

bool allows(Role role, std::string_view resource) {
    const auto rule = find_rule(resource);
    if (!rule) return false;
    switch (role) {
        case Role::kViewer:
            return rule->viewer;
        case Role::kOperator:
            return rule->operator_;
        case Role::kRobot:
            return rule->robot;
        case Role::kSensor:
            return rule->sensor;
    }
    return false;
}

bool may_act_as_robot(const Principal& principal, std::string_view robot_id) {
    if (principal.role != Role::kRobot || robot_id.empty()) return false;
    return std::any_of(principal.robot_ids.begin(), principal.robot_ids.end(),
                       [&](const std::string& allowed) {
                           if (!allowed.empty() && allowed.back() == '*') {
                               const std::string_view prefix(allowed.data(), allowed.size() - 1);
                               return robot_id.substr(0, prefix.size()) == prefix;
                           }
                           return robot_id == allowed;
                       });
}

bool may_report_as_sensor(const Principal& principal, std::string_view sensor) {
    if (sensor.empty()) return false;
    if (principal.role == Role::kOperator) return true;
    return principal.role == Role::kSensor && principal.name == sensor;
}

}  // namespace roomwise::security
