#include "vda5050_bridge/door_sensor_map.hpp"

#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace roomwise::vda5050 {
namespace {

using namespace testing;

const char* kMap = R"(
sensors:
  - {topic: zigbee2mqtt/door_3, door_id: 3}
  - {topic: building/door7, door_id: 7, field: state, open_when: OPEN}
)";

TEST(DoorSensorMap, ParsesWithDefaults) {
    const auto m = parse_door_sensor_map(kMap, {3, 7});
    ASSERT_TRUE(m.ok()) << m.status();
    ASSERT_EQ(m->size(), 2u);
    EXPECT_EQ((*m)[0].field, "contact");
    EXPECT_EQ((*m)[0].open_when, false);
    EXPECT_EQ((*m)[1].open_when, "OPEN");
}

TEST(DoorSensorMap, RejectsBadFiles) {
    EXPECT_FALSE(parse_door_sensor_map("sensors: [", {3}).ok());
    EXPECT_FALSE(parse_door_sensor_map("other: 1", {3}).ok());
    EXPECT_FALSE(parse_door_sensor_map("sensors: [{topic: a}]", {3}).ok());
    EXPECT_FALSE(parse_door_sensor_map("sensors: [{topic: a/#, door_id: 3}]", {3}).ok());
    EXPECT_FALSE(parse_door_sensor_map("sensors: [{topic: a, door_id: x}]", {3}).ok());
    const auto unknown = parse_door_sensor_map("sensors: [{topic: a, door_id: 99}]", {3});
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(std::string(unknown.status().message()).find("door_id 99"), std::string::npos)
        << unknown.status();
    EXPECT_FALSE(
        parse_door_sensor_map("sensors: [{topic: a, door_id: 3}, {topic: a, door_id: 3}]", {3})
            .ok());
}

class Reader : public ::testing::Test {
protected:
    Reader() : reader_(*parse_door_sensor_map(kMap, {3, 7}), std::chrono::seconds(60)) {}
    std::optional<agent::DoorObservation> read(const std::string& topic, const std::string& payload,
                                               int at_s) {
        auto r = reader_.on_message(topic, payload, t0() + std::chrono::seconds(at_s));
        EXPECT_TRUE(std::holds_alternative<std::optional<agent::DoorObservation>>(r)) << payload;
        return std::holds_alternative<Rejection>(r) ? std::nullopt : std::get<0>(r);
    }
    std::optional<RejectReason> rejected(const std::string& payload) {
        auto r = reader_.on_message("zigbee2mqtt/door_3", payload, t0());
        if (auto* rej = std::get_if<Rejection>(&r)) return rej->reason;
        return std::nullopt;
    }
    DoorSensorReader reader_;
};

TEST_F(Reader, ContactFalseMeansOpenAndRepeatsAreDropped) {
    auto o = read("zigbee2mqtt/door_3", R"({"contact":false,"battery":90})", 0);
    ASSERT_TRUE(o);
    EXPECT_EQ(o->door_id, 3);
    EXPECT_TRUE(o->open);
    EXPECT_EQ(o->measured_at, t0());
    EXPECT_FALSE(read("zigbee2mqtt/door_3", R"({"contact":false,"linkquality":40})", 10));
    o = read("zigbee2mqtt/door_3", R"({"contact":true})", 20);
    ASSERT_TRUE(o);
    EXPECT_FALSE(o->open);
    EXPECT_FALSE(read("zigbee2mqtt/door_3", R"({"contact":true})", 50));
    EXPECT_TRUE(read("zigbee2mqtt/door_3", R"({"contact":true})", 81));  // remeasured after 60 s
}

TEST_F(Reader, StringValues) {
    auto o = read("building/door7", R"({"state":"OPEN"})", 0);
    ASSERT_TRUE(o);
    EXPECT_TRUE(o->open);
    o = read("building/door7", R"({"state":"CLOSED"})", 1);
    ASSERT_TRUE(o);
    EXPECT_FALSE(o->open);
}

TEST_F(Reader, OtherTopicsAreNoReading) {
    EXPECT_FALSE(read("zigbee2mqtt/lamp", R"({"contact":true})", 0));
}

TEST_F(Reader, RejectsMalformedReadings) {
    EXPECT_EQ(rejected("{"), RejectReason::kNotJson);
    EXPECT_EQ(rejected("\xff"), RejectReason::kNotJson);
    EXPECT_EQ(rejected(R"({"battery":3})"), RejectReason::kSchema);
    EXPECT_EQ(rejected(R"({"contact":"yes"})"), RejectReason::kSchema);
    EXPECT_EQ(rejected(R"([true])"), RejectReason::kSchema);
    EXPECT_EQ(rejected(std::string(1000, '[') + std::string(1000, ']')), RejectReason::kTooDeep);
    EXPECT_EQ(rejected(std::string(70000, ' ')), RejectReason::kTooLarge);
}

}  // namespace
}  // namespace roomwise::vda5050
