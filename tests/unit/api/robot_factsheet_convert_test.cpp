// A robot's factsheet at the API edge: what RobotLink accepts (api::validate_factsheet, also
// through validate_robot_message), and domain <-> v1.RobotFactsheet with its proto3 JSON names
// (GET /v1/robots and the dashboard read those).
#include "api/robot_factsheet_convert.hpp"

#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "api/robot_message_validation.hpp"
#include "roomwise/v1/environment.pb.h"

namespace roomwise::api {
namespace {

using namespace std::chrono_literals;

v1::RobotFactsheet valid() {
    v1::RobotFactsheet f;
    f.set_protocol("VDA 5050");
    f.set_protocol_version("2.1.0");
    f.set_manufacturer("acme");
    f.set_serial_number("sn-1");
    f.set_series_name("S1");
    f.set_agv_kinematic("DIFF");
    f.set_agv_class("CARRIER");
    f.set_max_speed_mps(1.5);
    f.set_max_load_kg(20.0);
    f.add_localization_types("NATURAL");
    f.add_navigation_types("AUTONOMOUS");
    f.add_supported_actions("roomwise.senseDoor");
    return f;
}

std::string error_of(const v1::RobotFactsheet& f) {
    return std::string(validate_factsheet(f, "factsheet").message());
}

TEST(RobotFactsheetTest, AValidOneAndAnEmptyOnePass) {
    EXPECT_TRUE(validate_factsheet(valid(), "factsheet").ok());
    EXPECT_TRUE(validate_factsheet(v1::RobotFactsheet{}, "factsheet").ok());
}

TEST(RobotFactsheetTest, OutOfRangeFieldsAreRefusedByName) {
    auto f = valid();
    f.set_series_name(std::string(kMaxFactsheetTextBytes + 1, 'x'));
    EXPECT_NE(error_of(f).find("factsheet.series_name is 257 bytes"), std::string::npos)
        << error_of(f);
    f = valid();
    f.set_manufacturer(std::string("ac\0me", 5));
    EXPECT_NE(error_of(f).find("factsheet.manufacturer must not contain NUL"), std::string::npos)
        << error_of(f);
    f = valid();
    f.set_max_speed_mps(std::nan(""));
    EXPECT_NE(error_of(f).find("factsheet.max_speed_mps must be finite and >= 0"),
              std::string::npos)
        << error_of(f);
    f = valid();
    f.set_max_load_kg(-1.0);
    EXPECT_NE(error_of(f).find("factsheet.max_load_kg"), std::string::npos) << error_of(f);
    f = valid();
    f.set_max_speed_mps(std::numeric_limits<double>::infinity());
    EXPECT_FALSE(validate_factsheet(f, "factsheet").ok());
    f = valid();
    for (std::size_t i = 0; i < kMaxFactsheetListEntries; ++i) f.add_supported_actions("a");
    EXPECT_NE(error_of(f).find("factsheet.supported_actions holds 257 entries"),
              std::string::npos)
        << error_of(f);
    f = valid();
    f.add_localization_types(std::string(300, 'y'));
    EXPECT_NE(error_of(f).find("factsheet.localization_types[1] is 300 bytes"),
              std::string::npos)
        << error_of(f);
}

TEST(RobotFactsheetTest, RobotMessagesCarryingOneAreChecked) {
    v1::RobotMessage hello;
    hello.mutable_hello()->set_robot_id("r1");
    hello.mutable_hello()->set_battery(50);
    *hello.mutable_hello()->mutable_factsheet() = valid();
    EXPECT_TRUE(validate_robot_message(hello).ok());
    hello.mutable_hello()->mutable_factsheet()->set_max_load_kg(-3);
    const auto st = validate_robot_message(hello);
    EXPECT_TRUE(absl::IsInvalidArgument(st));
    EXPECT_NE(st.message().find("hello.factsheet.max_load_kg"), std::string::npos) << st;

    v1::RobotMessage update;
    *update.mutable_factsheet() = valid();
    EXPECT_TRUE(validate_robot_message(update).ok());
    update.mutable_factsheet()->set_agv_class(std::string(1000, 'c'));
    EXPECT_NE(validate_robot_message(update).message().find("factsheet.agv_class"),
              std::string::npos);
}

TEST(RobotFactsheetTest, DomainRoundTripAndJsonNames) {
    auto d = factsheet_from_proto(valid());
    EXPECT_EQ(d.manufacturer, "acme");
    EXPECT_EQ(d.max_speed_mps, std::optional(1.5));
    EXPECT_EQ(d.supported_actions, std::vector<std::string>{"roomwise.senseDoor"});
    d.received_at = domain::Timestamp{} + 1'800'000'000s;
    v1::Robot robot;
    to_proto(d, robot.mutable_factsheet());
    EXPECT_EQ(factsheet_from_proto(robot.factsheet()).series_name, "S1");
    std::string text;
    ASSERT_TRUE(google::protobuf::util::MessageToJsonString(robot, &text).ok());
    const auto j = nlohmann::json::parse(text)["factsheet"];
    EXPECT_EQ(j["protocolVersion"], "2.1.0");
    EXPECT_EQ(j["serialNumber"], "sn-1");
    EXPECT_EQ(j["agvKinematic"], "DIFF");
    EXPECT_DOUBLE_EQ(j["maxSpeedMps"].get<double>(), 1.5);
    EXPECT_EQ(j["supportedActions"], nlohmann::json::array({"roomwise.senseDoor"}));
    EXPECT_EQ(j["receivedAt"], "2027-01-15T08:00:00Z");

    // Not given: absent on the wire (proto3 optional), not 0; zero is kept as given.
    d.max_speed_mps.reset();
    d.max_load_kg = 0.0;
    v1::RobotFactsheet out;
    to_proto(d, &out);
    EXPECT_FALSE(out.has_max_speed_mps());
    EXPECT_TRUE(out.has_max_load_kg());
    text.clear();  // MessageToJsonString appends
    ASSERT_TRUE(google::protobuf::util::MessageToJsonString(out, &text).ok());
    EXPECT_FALSE(nlohmann::json::parse(text).contains("maxSpeedMps")) << text;
    EXPECT_EQ(factsheet_from_proto(out).max_speed_mps, std::nullopt);
    EXPECT_EQ(factsheet_from_proto(out).max_load_kg, std::optional(0.0));
}

}  // namespace
}  // namespace roomwise::api
