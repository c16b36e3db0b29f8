#include "vda5050_bridge/topics.hpp"

#include <gtest/gtest.h>

namespace roomwise::vda5050 {
namespace {

TEST(Topics, NamesFollowTheSpecLayout) {
    const VehicleId v{"uagv", "acme", "sn-1"};
    EXPECT_EQ(topic_name(v, Topic::kOrder), "uagv/v2/acme/sn-1/order");
    EXPECT_EQ(topic_name(v, Topic::kInstantActions), "uagv/v2/acme/sn-1/instantActions");
    EXPECT_EQ(topic_name(v, Topic::kConnection), "uagv/v2/acme/sn-1/connection");
}

TEST(Topics, QosAndRetainPerSpec) {
    EXPECT_EQ(topic_rules(Topic::kConnection).qos, 1);
    EXPECT_TRUE(topic_rules(Topic::kConnection).retained);
    EXPECT_TRUE(topic_rules(Topic::kFactsheet).retained);
    EXPECT_EQ(topic_rules(Topic::kFactsheet).qos, 0);
    for (auto t : {Topic::kOrder, Topic::kInstantActions, Topic::kState, Topic::kVisualization}) {
        EXPECT_EQ(topic_rules(t).qos, 0);
        EXPECT_FALSE(topic_rules(t).retained);
    }
}

TEST(Topics, ParseRoundTripsAndRejectsOthers) {
    const auto p = parse_topic("uagv/v2/acme/sn-1/state");
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p->vehicle, (VehicleId{"uagv", "acme", "sn-1"}));
    EXPECT_EQ(p->topic, Topic::kState);
    EXPECT_FALSE(parse_topic("uagv/v1/acme/sn-1/state"));
    EXPECT_FALSE(parse_topic("uagv/v2/acme/sn-1/stat"));
    EXPECT_FALSE(parse_topic("uagv/v2/acme//state"));
    EXPECT_FALSE(parse_topic("uagv/v2/acme/sn-1/state/extra"));
    EXPECT_FALSE(parse_topic(""));
}

TEST(Topics, LevelsMayNotHoldWildcards) {
    EXPECT_TRUE(check_topic_level("serialNumber", "sn-1").ok());
    EXPECT_FALSE(check_topic_level("serialNumber", "").ok());
    EXPECT_FALSE(check_topic_level("serialNumber", "a/b").ok());
    EXPECT_FALSE(check_topic_level("manufacturer", "a+").ok());
    const auto st = check_topic_level("manufacturer", "#");
    EXPECT_NE(std::string(st.message()).find("manufacturer '#'"), std::string::npos) << st;
}

}  // namespace
}  // namespace roomwise::vda5050
