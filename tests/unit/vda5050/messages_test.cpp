#include "vda5050_bridge/messages.hpp"

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "vda5050_bridge/door_actions.hpp"
#include "vda5050_bridge/schema_validator.hpp"
#include "vda5050_bridge/wire_time.hpp"

namespace roomwise::vda5050 {
namespace {

using namespace testing;

class Messages : public ::testing::Test {
protected:
    void SetUp() override {
        auto v = SchemaValidator::create();
        ASSERT_TRUE(v.ok()) << v.status();
        validator_ = *v;
    }
    std::shared_ptr<const SchemaValidator> validator_;
};

TEST_F(Messages, WireTimeHasMillisecondsAndZ) {
    const auto t = t0() + std::chrono::milliseconds(1234);
    EXPECT_EQ(format_wire_time(t), "2027-01-15T08:00:01.234Z");
    EXPECT_EQ(parse_wire_time("2027-01-15T08:00:01.234Z"), t);
    EXPECT_EQ(parse_wire_time("2027-01-15T09:00:01.234+01:00"), t);
    EXPECT_FALSE(parse_wire_time("yesterday"));
}

TEST_F(Messages, BuiltMessagesValidateAgainstTheOfficialSchemas) {
    auto plan = plan_order(execute_into_room(), start(), options());
    const auto order = first_order(plan, options(), header());
    EXPECT_TRUE(validator_->validate(Topic::kOrder, to_json(order)).ok())
        << validator_->validate(Topic::kOrder, to_json(order)) << "\n"
        << to_json(order).dump(2);

    InstantActions ia{header(), {Action{"cancelOrder", "c-1", BlockingType::kNone, {}, ""}}};
    EXPECT_TRUE(validator_->validate(Topic::kInstantActions, to_json(ia)).ok());

    State s = state_of("roomwise-42", 2, {{"goal-7-s4", 4, true}});
    s.edge_states = {{"e3", 3, true}};
    s.action_states = {{"a", kSenseDoorAction, ActionStatus::kFailed, "closed"}};
    s.errors = {{kDoorClosedError, ErrorLevel::kFatal, "door 1 closed", {{"nodeId", "door-1-s2"}}}};
    s.information = {door_state_info({1, t0(), true})};
    EXPECT_TRUE(validator_->validate(Topic::kState, to_json(s)).ok())
        << validator_->validate(Topic::kState, to_json(s));

    EXPECT_TRUE(validator_
                    ->validate(Topic::kConnection,
                               to_json(Connection{header(), ConnectionState::kConnectionBroken}))
                    .ok());
    EXPECT_TRUE(
        validator_->validate(Topic::kVisualization, visualization_json(header(), s.position)).ok());
}

TEST_F(Messages, StateRoundTrips) {
    State s = state_of("o-1", 4, {{"n6", 6, false}});
    s.driving = true;
    s.charging = true;
    s.action_states = {{"a-1", "pick", ActionStatus::kRunning, ""}};
    const auto back = parse_state(to_json(s));
    ASSERT_TRUE(back.ok()) << back.status();
    EXPECT_EQ(back->order_id, "o-1");
    EXPECT_EQ(back->last_node_sequence_id, 4u);
    ASSERT_EQ(back->node_states.size(), 1u);
    EXPECT_FALSE(back->node_states[0].released);
    EXPECT_TRUE(back->driving);
    EXPECT_TRUE(back->charging);
    EXPECT_DOUBLE_EQ(back->battery_charge_pct, 80);
    ASSERT_EQ(back->action_states.size(), 1u);
    EXPECT_EQ(back->action_states[0].status, ActionStatus::kRunning);
    EXPECT_EQ(back->header.timestamp, t0());
}

TEST_F(Messages, OrderRoundTripsWithActions) {
    auto plan = plan_order(execute_into_room(), start(), options());
    const auto order = first_order(plan, options(), header());
    const auto back = parse_order(to_json(order));
    ASSERT_TRUE(back.ok()) << back.status();
    ASSERT_EQ(back->nodes.size(), order.nodes.size());
    bool door_action = false;
    for (const auto& n : back->nodes) {
        for (const auto& a : n.actions) {
            if (sensed_door(a) == 1) door_action = fails_if_closed(a);
        }
    }
    EXPECT_TRUE(door_action);
}

TEST_F(Messages, DoorInformationParsesAndSkipsMalformed) {
    State s = state_of("", 0);
    s.information = {
        door_state_info({3, t0(), false}),
        Information{kDoorStateInfo,
                    "",
                    {{"doorId", "x"}, {"open", "true"}, {"measuredAt", "2027-01-15T08:00:00Z"}},
                    false},
        Information{kDoorStateInfo,
                    "",
                    {{"doorId", "4"}, {"open", "maybe"}, {"measuredAt", "2027-01-15T08:00:00Z"}},
                    false},
        Information{"other", "", {}, false}};
    const auto obs = door_observations(s);
    ASSERT_EQ(obs.size(), 1u);
    EXPECT_EQ(obs[0].door_id, 3);
    EXPECT_FALSE(obs[0].open);
    EXPECT_EQ(obs[0].measured_at, t0());
}

TEST_F(Messages, ConnectionAndFactsheet) {
    const auto c = parse_connection(to_json(Connection{header(), ConnectionState::kOffline}));
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->state, ConnectionState::kOffline);
    nlohmann::json f = {
        {"typeSpecification",
         {{"seriesName", "S1"},
          {"agvKinematic", "DIFF"},
          {"agvClass", "CARRIER"},
          {"maxLoadMass", 20}}},
        {"physicalParameters", {{"speedMax", 1.5}}},
        {"protocolFeatures", {{"agvActions", {{{"actionType", kSenseDoorAction}}}}}}};
    const auto s = parse_factsheet(f);
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->series_name, "S1");
    EXPECT_NE(s->text().find("roomwise.senseDoor"), std::string::npos) << s->text();
}

}  // namespace
}  // namespace roomwise::vda5050
