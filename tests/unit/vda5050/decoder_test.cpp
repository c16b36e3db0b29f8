#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "vda5050_bridge/message_counter.hpp"
#include "vda5050_bridge/message_decoder.hpp"

namespace roomwise::vda5050 {
namespace {

using namespace testing;

class Decoder : public ::testing::Test {
protected:
    void SetUp() override {
        auto v = SchemaValidator::create();
        ASSERT_TRUE(v.ok()) << v.status();
        decoder_.emplace(*v, DecoderLimits{4096, 32});
    }
    /// The rejection reason, or nullopt when accepted; also counts like the bridge does.
    std::optional<RejectReason> reason(Topic t, std::string_view payload) {
        auto r = decoder_->decode(t, payload);
        if (auto* rej = std::get_if<Rejection>(&r)) {
            counter_.rejected(t, rej->reason);
            EXPECT_FALSE(rej->message.empty());
            return rej->reason;
        }
        counter_.accepted(t);
        return std::nullopt;
    }
    std::optional<MessageDecoder> decoder_;
    MessageCounter counter_;
};

std::string good_state() { return to_json(state_of("o", 0)).dump(); }

TEST_F(Decoder, AcceptsAValidState) {
    EXPECT_EQ(reason(Topic::kState, good_state()), std::nullopt);
}

TEST_F(Decoder, RejectsWhatIsNotJson) {
    for (std::string_view bad : {"", "{", "}", "nul", "{\"a\":}", "\xff\xfe\x00", "[1,2",
                                 "{\"headerId\":1,}", "\"\\ud800\""}) {
        EXPECT_EQ(reason(Topic::kState, bad), RejectReason::kNotJson) << bad;
    }
}

TEST_F(Decoder, RejectsDeepNestingWithoutRecursingIntoIt) {
    DecoderLimits big{1 << 22, 32};
    auto v = SchemaValidator::create();
    MessageDecoder d(*v, big);
    const std::string deep = std::string(200000, '[') + std::string(200000, ']');
    auto r = d.decode(Topic::kState, deep);
    ASSERT_TRUE(std::holds_alternative<Rejection>(r));
    EXPECT_EQ(std::get<Rejection>(r).reason, RejectReason::kTooDeep);
    const std::string deep_obj =
        "{\"information\":" + std::string(100, '[') + std::string(100, ']') + "}";
    EXPECT_EQ(reason(Topic::kState, deep_obj), RejectReason::kTooDeep);
}

TEST_F(Decoder, RejectsOversizedPayloads) {
    EXPECT_EQ(reason(Topic::kState, std::string(5000, ' ') + good_state()),
              RejectReason::kTooLarge);
}

TEST_F(Decoder, RejectsSchemaViolations) {
    auto s = to_json(state_of("o", 0));
    auto without = s;
    without.erase("batteryState");
    EXPECT_EQ(reason(Topic::kState, without.dump()), RejectReason::kSchema);
    auto wrong_type = s;
    wrong_type["driving"] = "yes";
    EXPECT_EQ(reason(Topic::kState, wrong_type.dump()), RejectReason::kSchema);
    auto text_id = s;
    text_id["headerId"] = "1";
    EXPECT_EQ(reason(Topic::kState, text_id.dump()), RejectReason::kSchema);
    auto bad_time = s;
    bad_time["timestamp"] = "tomorrow";
    EXPECT_EQ(reason(Topic::kState, bad_time.dump()), RejectReason::kSchema);
    auto bad_enum = s;
    bad_enum["operatingMode"] = "TURBO";
    EXPECT_EQ(reason(Topic::kState, bad_enum.dump()), RejectReason::kSchema);
    EXPECT_EQ(reason(Topic::kState, "[]"), RejectReason::kSchema);
    EXPECT_EQ(reason(Topic::kState, "42"), RejectReason::kSchema);
    EXPECT_EQ(reason(Topic::kState, "null"), RejectReason::kSchema);
    EXPECT_EQ(
        reason(
            Topic::kConnection,
            R"({"headerId":1,"timestamp":"2027-01-15T08:00:00Z","version":"2.1.0","manufacturer":"a","serialNumber":"b","connectionState":"MAYBE"})"),
        RejectReason::kSchema);
    // A valid state is not a valid order.
    EXPECT_EQ(reason(Topic::kOrder, good_state()), RejectReason::kSchema);
}

TEST_F(Decoder, HostileValuesAreRejectedOrParsedSafely) {
    auto s = to_json(state_of("o", 0));
    // Numbers beyond double: nlohmann rejects 1e400 as not JSON it can represent.
    std::string huge = good_state();
    huge.replace(huge.find("\"headerId\":1"), 12, "\"headerId\":1e400");
    EXPECT_TRUE(reason(Topic::kState, huge).has_value());
    // NUL and control characters inside strings are just strings.
    s["orderId"] = std::string("a\0b\x01", 4);
    EXPECT_EQ(reason(Topic::kState, s.dump()), std::nullopt);
    // The state schema sets no bounds on integers: a negative headerId and a sequence id
    // beyond uint32 pass it, and parse_state reads both as 0 instead of wrapping.
    auto big = to_json(state_of("o", 0));
    big["lastNodeSequenceId"] = int64_t{1'000'000'000'000'000'000};
    big["headerId"] = -5;
    EXPECT_EQ(reason(Topic::kState, big.dump()), std::nullopt);
    const auto parsed = parse_state(big);
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(parsed->last_node_sequence_id, 0u);
    EXPECT_EQ(parsed->header.header_id, 0u);
}

TEST_F(Decoder, CountsRejectionsByTopicAndReason) {
    (void)reason(Topic::kState, "{");
    (void)reason(Topic::kState, "{");
    (void)reason(Topic::kConnection, "[]");
    (void)reason(Topic::kState, good_state());
    EXPECT_EQ(counter_.rejected_total(), 3u);
    EXPECT_EQ(counter_.accepted_count(Topic::kState), 1u);
    const auto text = counter_.exposition();
    EXPECT_NE(
        text.find(
            "roomwise_vda5050_messages_rejected_total{topic=\"state\",reason=\"not_json\"} 2"),
        std::string::npos)
        << text;
    EXPECT_NE(
        text.find(
            "roomwise_vda5050_messages_rejected_total{topic=\"connection\",reason=\"schema\"} 1"),
        std::string::npos)
        << text;
}

}  // namespace
}  // namespace roomwise::vda5050

namespace roomwise::vda5050 {
namespace {

TEST(Printable, EscapesWhatALogLineShouldNotHold) {
    EXPECT_EQ(printable("ok"), "ok");
    EXPECT_EQ(printable(std::string_view("a\xff\n\0b", 5)), "a\\xff\\x0a\\x00b");
    EXPECT_EQ(printable(std::string(400, 'x')).size(), 303u);
}

}  // namespace
}  // namespace roomwise::vda5050
