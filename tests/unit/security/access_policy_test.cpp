#include "security/access_policy.hpp"

#include <google/protobuf/descriptor.h>
#include <gtest/gtest.h>

#include <set>

#include "roomwise/v1/environment.pb.h"
#include "roomwise/v1/robot_link.pb.h"
#include "roomwise/v1/tasks.pb.h"
#include "roomwise/v1/weights.pb.h"

namespace roomwise::security {
namespace {

TEST(AccessPolicy, EveryServedMethodHasARule) {
    // A method added to the contract without a rule would be denied to everyone; this test
    // says so before a user does.
    const auto* pool = google::protobuf::DescriptorPool::generated_pool();
    // Link the generated files so their descriptors are in the pool.
    (void)v1::Task::descriptor();
    (void)v1::Weights::descriptor();
    (void)v1::Building::descriptor();
    (void)v1::RobotMessage::descriptor();
    std::set<std::string> methods;
    for (const char* service : {"roomwise.v1.RobotLink", "roomwise.v1.TaskService",
                                "roomwise.v1.EnvironmentService", "roomwise.v1.WeightsService"}) {
        const auto* s = pool->FindServiceByName(service);
        ASSERT_NE(s, nullptr) << service;
        for (int i = 0; i < s->method_count(); ++i) {
            const auto name = "/" + s->full_name() + "/" + s->method(i)->name();
            methods.insert(name);
            EXPECT_TRUE(find_rule(name).has_value()) << name << " has no access rule";
        }
    }
    // ...and no rule names a method that does not exist (a typo would leave one unguarded).
    for (const auto& rule : access_rules()) {
        if (rule.resource.front() != '/') continue;  // HTTP resources
        EXPECT_TRUE(methods.contains(std::string(rule.resource))) << rule.resource;
    }
}

TEST(AccessPolicy, ViewerReadsButDoesNotAct) {
    EXPECT_TRUE(allows(Role::kViewer, "/roomwise.v1.TaskService/ListTasks"));
    EXPECT_TRUE(allows(Role::kViewer, "/roomwise.v1.TaskService/GetTask"));
    EXPECT_TRUE(allows(Role::kViewer, "/roomwise.v1.WeightsService/GetWeights"));
    EXPECT_TRUE(allows(Role::kViewer, "/roomwise.v1.EnvironmentService/ListRobots"));
    EXPECT_TRUE(allows(Role::kViewer, http_resource::kEvents));
    EXPECT_FALSE(allows(Role::kViewer, "/roomwise.v1.TaskService/SubmitTask"));
    EXPECT_FALSE(allows(Role::kViewer, "/roomwise.v1.TaskService/SubmitChain"));
    EXPECT_FALSE(allows(Role::kViewer, "/roomwise.v1.TaskService/CancelTask"));
    EXPECT_FALSE(allows(Role::kViewer, "/roomwise.v1.WeightsService/UpdateWeights"));
    EXPECT_FALSE(allows(Role::kViewer, "/roomwise.v1.EnvironmentService/UpdateChargingStation"));
    EXPECT_FALSE(allows(Role::kViewer, method::kRobotLinkConnect));
}

TEST(AccessPolicy, OperatorHasTheWholeUserApiButNoRobotStream) {
    for (const auto& rule : access_rules()) {
        if (rule.resource == method::kRobotLinkConnect) {
            EXPECT_FALSE(allows(Role::kOperator, rule.resource));
        } else {
            EXPECT_TRUE(allows(Role::kOperator, rule.resource)) << rule.resource;
        }
    }
}

TEST(AccessPolicy, RobotGetsItsStreamTheMapAndTheClockOnly) {
    std::set<std::string_view> robot;
    for (const auto& rule : access_rules()) {
        if (allows(Role::kRobot, rule.resource)) robot.insert(rule.resource);
    }
    EXPECT_EQ(robot, (std::set<std::string_view>{method::kRobotLinkConnect,
                                                 "/roomwise.v1.EnvironmentService/GetBuilding",
                                                 "/roomwise.v1.EnvironmentService/GetClock"}));
    EXPECT_FALSE(find_rule(method::kRobotLinkConnect)->rate_limited);
}

TEST(AccessPolicy, SensorReportsDoorStatesAndReadsOnlyTheDoorsTheMapAndTheClock) {
    std::set<std::string_view> sensor;
    for (const auto& rule : access_rules()) {
        if (allows(Role::kSensor, rule.resource)) sensor.insert(rule.resource);
    }
    EXPECT_EQ(sensor, (std::set<std::string_view>{method::kReportDoorStates,
                                                  "/roomwise.v1.EnvironmentService/ListDoors",
                                                  "/roomwise.v1.EnvironmentService/GetBuilding",
                                                  "/roomwise.v1.EnvironmentService/GetClock"}));
    EXPECT_FALSE(allows(Role::kRobot, method::kReportDoorStates));
    EXPECT_FALSE(allows(Role::kViewer, method::kReportDoorStates));
    EXPECT_TRUE(allows(Role::kOperator, method::kReportDoorStates));
}

TEST(AccessPolicy, SensorIdentity) {
    Principal contacts{"contacts-east", Role::kSensor, {}, false};
    EXPECT_TRUE(may_report_as_sensor(contacts, "contacts-east"));
    EXPECT_FALSE(may_report_as_sensor(contacts, "contacts-west"));
    EXPECT_FALSE(may_report_as_sensor(contacts, ""));
    Principal op{"alice", Role::kOperator, {}, false};
    EXPECT_TRUE(may_report_as_sensor(op, "contacts-west"));
    Principal robot{"contacts-east", Role::kRobot, {"contacts-east"}, false};
    EXPECT_FALSE(may_report_as_sensor(robot, "contacts-east"));
}

TEST(AccessPolicy, UnknownResourcesAreDenied) {
    for (auto role : {Role::kViewer, Role::kOperator, Role::kRobot, Role::kSensor}) {
        EXPECT_FALSE(allows(role, "/roomwise.v1.TaskService/DropAllTables"));
        EXPECT_FALSE(allows(role, ""));
    }
}

TEST(AccessPolicy, RobotIdentity) {
    Principal cert{"robot-7", Role::kRobot, {"robot-7", "robot-7.fleet.local"}, true};
    EXPECT_TRUE(may_act_as_robot(cert, "robot-7"));
    EXPECT_TRUE(may_act_as_robot(cert, "robot-7.fleet.local"));
    EXPECT_FALSE(may_act_as_robot(cert, "robot-8"));
    EXPECT_FALSE(may_act_as_robot(cert, "robot-77"));
    EXPECT_FALSE(may_act_as_robot(cert, ""));

    Principal fleet{"fleet", Role::kRobot, {"sim-*"}, false};
    EXPECT_TRUE(may_act_as_robot(fleet, "sim-1"));
    EXPECT_TRUE(may_act_as_robot(fleet, "sim-"));
    EXPECT_FALSE(may_act_as_robot(fleet, "robot-1"));
    EXPECT_FALSE(may_act_as_robot(fleet, "sim"));

    Principal op{"alice", Role::kOperator, {"*"}, false};
    EXPECT_FALSE(may_act_as_robot(op, "robot-1"));  // only robots speak for robots
}

TEST(AccessPolicy, Roles) {
    for (auto role : {Role::kViewer, Role::kOperator, Role::kRobot, Role::kSensor}) {
        EXPECT_EQ(parse_role(to_string(role)), role);
    }
    EXPECT_FALSE(parse_role("admin").has_value());
    EXPECT_FALSE(parse_role("Operator").has_value());
}

}  // namespace
}  // namespace roomwise::security
