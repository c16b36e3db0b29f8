// The factsheet path of the bridge: a factsheet message (section 6.15) -> the schema check ->
// vda5050::Factsheet -> roomwise.v1.RobotFactsheet on the RobotLink stream; when the bridge
// asks for one (factsheetRequest); and the simulated vehicle's own factsheet.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "fixtures.hpp"
#include "vda5050_bridge/factsheet_proto.hpp"
#include "vda5050_bridge/factsheet_request.hpp"
#include "vda5050_bridge/message_decoder.hpp"
#include "vda5050_bridge/messages.hpp"
#include "vda5050_bridge/schema_validator.hpp"
#include "vda5050_bridge/vehicle/simulated_vehicle.hpp"

namespace roomwise::vda5050 {
namespace {

using namespace testing;
using nlohmann::json;

std::shared_ptr<const SchemaValidator> validator() {
    static const auto v = *SchemaValidator::create();
    return v;
}

SimulatedVehicleConfig vehicle_config() {
    SimulatedVehicleConfig c;
    c.id = testing::vehicle();
    c.motion = {1.25, 2.0};
    return c;
}

/// The simulated vehicle's factsheet: schema-valid, every field Roomwise reads present.
json sample() {
    SimulatedVehicle v(vehicle_config(), start(), 90.0);
    return v.factsheet(header());
}

TEST(Factsheet, TheSimulatedVehiclesFactsheetIsValidAndCarriesItsMotionLimits) {
    const auto f = sample();
    EXPECT_TRUE(validator()->validate(Topic::kFactsheet, f).ok())
        << validator()->validate(Topic::kFactsheet, f);
    EXPECT_DOUBLE_EQ(f["physicalParameters"]["speedMax"].get<double>(), 1.25);
    EXPECT_DOUBLE_EQ(f["physicalParameters"]["angularSpeedMax"].get<double>(), 2.0);
}

TEST(Factsheet, AValidOneMapsEveryFieldToTheRobotLink) {
    auto f = parse_factsheet(sample());
    ASSERT_TRUE(f.ok()) << f.status();
    EXPECT_EQ(f->version, "2.1.0");
    EXPECT_EQ(f->manufacturer, "acme");
    EXPECT_EQ(f->serial_number, "sn-1");
    EXPECT_EQ(f->series_name, "roomwise-sim");
    EXPECT_EQ(f->series_description, "Roomwise simulated office robot");
    EXPECT_EQ(f->agv_kinematic, "DIFF");
    EXPECT_EQ(f->agv_class, "CARRIER");
    EXPECT_EQ(f->max_speed_mps, std::optional(1.25));
    EXPECT_EQ(f->max_load_kg, std::optional(10.0));
    EXPECT_EQ(f->localization_types, std::vector<std::string>{"NATURAL"});
    EXPECT_EQ(f->navigation_types, std::vector<std::string>{"AUTONOMOUS"});
    ASSERT_FALSE(f->actions.empty());
    EXPECT_EQ(f->actions.front(), "roomwise.senseDoor");
    EXPECT_EQ(f->actions.back(), "factsheetRequest");

    const auto p = to_proto(*f);
    EXPECT_EQ(p.protocol(), "VDA 5050");
    EXPECT_EQ(p.protocol_version(), "2.1.0");
    EXPECT_EQ(p.manufacturer(), "acme");
    EXPECT_EQ(p.serial_number(), "sn-1");
    EXPECT_EQ(p.series_name(), "roomwise-sim");
    EXPECT_EQ(p.agv_kinematic(), "DIFF");
    EXPECT_EQ(p.agv_class(), "CARRIER");
    ASSERT_TRUE(p.has_max_speed_mps());
    EXPECT_DOUBLE_EQ(p.max_speed_mps(), 1.25);
    ASSERT_TRUE(p.has_max_load_kg());
    EXPECT_DOUBLE_EQ(p.max_load_kg(), 10.0);
    EXPECT_EQ(p.localization_types_size(), 1);
    EXPECT_EQ(p.navigation_types(0), "AUTONOMOUS");
    EXPECT_EQ(static_cast<std::size_t>(p.supported_actions_size()), f->actions.size());
    EXPECT_FALSE(p.has_received_at());  // the server stamps it
}

TEST(Factsheet, MissingOptionalFieldsReadAsAbsent) {
    auto j = sample();
    j["typeSpecification"].erase("seriesDescription");  // optional in the schema
    j["physicalParameters"].erase("angularSpeedMax");
    ASSERT_TRUE(validator()->validate(Topic::kFactsheet, j).ok());
    auto f = parse_factsheet(j);
    ASSERT_TRUE(f.ok());
    EXPECT_EQ(f->series_description, "");
    // Fields the schema requires, missing anyway (a message not validated): absent, no throw.
    j.erase("physicalParameters");
    j["typeSpecification"].erase("maxLoadMass");
    j["protocolFeatures"]["agvActions"] = json::array();
    f = parse_factsheet(j);
    ASSERT_TRUE(f.ok());
    EXPECT_EQ(f->max_speed_mps, std::nullopt);
    EXPECT_EQ(f->max_load_kg, std::nullopt);
    EXPECT_TRUE(f->actions.empty());
    const auto p = to_proto(*f);
    EXPECT_FALSE(p.has_max_speed_mps());
    EXPECT_FALSE(p.has_max_load_kg());
    EXPECT_EQ(p.supported_actions_size(), 0);
    EXPECT_TRUE(parse_factsheet(json::object()).ok());
}

TEST(Factsheet, WrongTypesReadAsEmptyWithoutThrowing) {
    auto j = sample();
    j["typeSpecification"]["seriesName"] = 5;
    j["typeSpecification"]["localizationTypes"] = {1, "RFID", nullptr};
    j["physicalParameters"]["speedMax"] = "fast";
    j["protocolFeatures"]["agvActions"] = {json{{"actionType", 3}}, "x", json{{"other", 1}}};
    auto f = parse_factsheet(j);
    ASSERT_TRUE(f.ok());
    EXPECT_EQ(f->series_name, "");
    EXPECT_EQ(f->localization_types, std::vector<std::string>{"RFID"});
    EXPECT_EQ(f->max_speed_mps, std::nullopt);
    EXPECT_TRUE(f->actions.empty());
}

TEST(Factsheet, WhatTheServerWouldRefuseIsRejectedNamingTheField) {
    EXPECT_FALSE(parse_factsheet(json::array()).ok());
    EXPECT_FALSE(parse_factsheet(json("factsheet")).ok());
    auto j = sample();
    j["typeSpecification"]["seriesName"] = std::string(kFactsheetMaxTextBytes + 44, 'x');
    ASSERT_TRUE(validator()->validate(Topic::kFactsheet, j).ok());  // the schema allows it
    auto f = parse_factsheet(j);
    ASSERT_FALSE(f.ok());
    EXPECT_NE(f.status().message().find("typeSpecification.seriesName is 300 bytes"),
              std::string::npos)
        << f.status();
    j = sample();
    auto& actions = j["protocolFeatures"]["agvActions"];
    const auto one = actions[0];
    while (actions.size() <= kFactsheetMaxEntries) actions.push_back(one);
    f = parse_factsheet(j);
    ASSERT_FALSE(f.ok());
    EXPECT_NE(f.status().message().find("protocolFeatures.agvActions holds 257 entries"),
              std::string::npos)
        << f.status();
    j = sample();
    j["protocolFeatures"]["agvActions"][1]["actionType"] = std::string(500, 'a');
    f = parse_factsheet(j);
    ASSERT_FALSE(f.ok());
    EXPECT_NE(f.status().message().find("protocolFeatures.agvActions[1].actionType"),
              std::string::npos)
        << f.status();
    j = sample();
    j["physicalParameters"]["speedMax"] = std::numeric_limits<double>::infinity();
    f = parse_factsheet(j);
    ASSERT_FALSE(f.ok());
    EXPECT_NE(f.status().message().find("speedMax is not finite"), std::string::npos);
}

TEST(Factsheet, TheDecoderRejectsInvalidAndHostileFactsheets) {
    MessageDecoder decoder(validator());
    const auto reason = [&](std::string_view payload) -> std::optional<RejectReason> {
        auto r = decoder.decode(Topic::kFactsheet, payload);
        if (auto* rej = std::get_if<Rejection>(&r)) return rej->reason;
        return std::nullopt;
    };
    EXPECT_EQ(reason(sample().dump()), std::nullopt);
    EXPECT_EQ(reason("{\"typeSpecification\":"), RejectReason::kNotJson);
    EXPECT_EQ(reason("\xff\xfe"), RejectReason::kNotJson);
    EXPECT_EQ(reason(std::string(100, '[') + std::string(100, ']')), RejectReason::kTooDeep);
    auto j = sample();
    j["typeSpecification"]["agvKinematic"] = "HOVER";  // not DIFF, OMNI, THREEWHEEL
    EXPECT_EQ(reason(j.dump()), RejectReason::kSchema);
    j = sample();
    j.erase("typeSpecification");
    EXPECT_EQ(reason(j.dump()), RejectReason::kSchema);
    j = sample();
    j["typeSpecification"]["maxLoadMass"] = -5;
    EXPECT_EQ(reason(j.dump()), RejectReason::kSchema);
    EXPECT_STREQ(to_string(RejectReason::kUnusable), "unusable");
}

TEST(Factsheet, IsRequestedOnlyFromAnOnlineVehicleWithoutOneAfterTheWaitAndThenSeldom) {
    using namespace std::chrono_literals;
    const FactsheetRequestPolicy p{2s, 30s};
    const std::chrono::steady_clock::time_point t{100s};
    EXPECT_FALSE(factsheet_request_due(p, false, std::nullopt, std::nullopt, t));  // offline
    EXPECT_FALSE(factsheet_request_due(p, false, t - 1s, std::nullopt, t));  // retained soon
    EXPECT_TRUE(factsheet_request_due(p, false, t - 2s, std::nullopt, t));
    EXPECT_FALSE(factsheet_request_due(p, true, t - 60s, std::nullopt, t));  // has one
    EXPECT_FALSE(factsheet_request_due(p, false, t - 60s, t - 29s, t));      // asked lately
    EXPECT_TRUE(factsheet_request_due(p, false, t - 60s, t - 30s, t));
}

}  // namespace
}  // namespace roomwise::vda5050
