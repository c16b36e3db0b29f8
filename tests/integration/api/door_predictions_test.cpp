// Issue 16 item 7: the active model's prediction on the wire, gRPC and REST, from a server
// whose allocator reads a Predictor (this executable's ServerEnvironment runs --predictor
// pooled). Label pg.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <httplib.h>

#include <chrono>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "roomwise/v1/environment.grpc.pb.h"
#include "server_env.hpp"

namespace roomwise::api::testing {
namespace {

using ::testing::HasSubstr;
using nlohmann::json;

const bool kPooled = [] {
    set_config_hook([](app::Config& c) { c.predictor = "pooled"; });
    return true;
}();

constexpr int kDoors = 16;
constexpr int kLearnedDoor = 3;

class DoorPredictionsTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        // A week of door 3's history, every 10 minutes until 20 minutes ago: open 10:00-12:00
        // UTC, closed otherwise. Imports reach the predictor like the robots' measurements.
        auto stub = v1::EnvironmentService::NewStub(ServerEnvironment::get().channel());
        const auto now_s = std::chrono::duration_cast<std::chrono::seconds>(
                               std::chrono::system_clock::now().time_since_epoch())
                               .count();
        v1::ImportMeasurementsRequest req;
        req.set_source("prediction-test-log");
        for (std::int64_t t = now_s - 7 * 86400; t < now_s - 1200; t += 600) {
            auto* r = req.add_readings();
            r->set_id(std::to_string(t));
            r->set_door_id(kLearnedDoor);
            r->mutable_measured_at()->set_seconds(t);
            const auto hour = (t % 86400) / 3600;
            r->set_open(hour >= 10 && hour < 12);
        }
        v1::ImportMeasurementsResponse resp;
        auto st = stub->ImportMeasurements(context().get(), req, &resp);
        ASSERT_TRUE(st.ok()) << st.error_message();
        ASSERT_EQ(resp.stored(), req.readings_size());
    }
    void SetUp() override {
        ASSERT_TRUE(kPooled);
        stub_ = v1::EnvironmentService::NewStub(ServerEnvironment::get().channel());
    }
    static httplib::Result get(const std::string& path) {
        httplib::Client http("127.0.0.1", ServerEnvironment::get().http_port());
        http.set_read_timeout(10, 0);
        return http.Get(path);
    }
    std::unique_ptr<v1::EnvironmentService::Stub> stub_;
};

TEST_F(DoorPredictionsTest, GrpcAnswersWithThePredictorsLearnedProfileAndItsUncertainty) {
    v1::ListDoorPredictionsRequest req;
    req.set_weekday(2);
    req.set_horizon_hours(24);
    v1::ListDoorPredictionsResponse resp;
    auto st = stub_->ListDoorPredictions(context().get(), req, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(resp.model(), "pooled");
    EXPECT_EQ(resp.horizon_hours(), 24);
    ASSERT_EQ(resp.doors_size(), kDoors);
    std::map<int, v1::DoorPrediction> by_door;
    for (const auto& d : resp.doors()) by_door[d.door_id()] = d;
    const auto& learned = by_door.at(kLearnedDoor);
    const auto& unmeasured = by_door.at(9);
    ASSERT_EQ(learned.hours_size(), 24);
    EXPECT_GT(learned.hours(10).p_open(), 0.8);
    EXPECT_GT(learned.hours(11).p_open(), 0.8);
    EXPECT_LT(learned.hours(15).p_open(), 0.2);
    EXPECT_LT(learned.hours(22).p_open(), 0.2);
    // A week of evidence: far more certain than about a door never measured.
    EXPECT_LT(learned.hours(15).uncertainty(), unmeasured.hours(15).uncertainty());
    EXPECT_GT(unmeasured.hours(15).uncertainty(), 0.1);
    EXPECT_EQ(learned.description(), "");  // pooled has nothing to add (auto names its choice)
    // Door 3 is next likely open at 10:00 or 11:00 UTC within the day ahead (or now, when now is
    // between 10:00 and 12:00).
    ASSERT_TRUE(learned.has_next_likely_open());
    const auto next = learned.next_likely_open().seconds();
    const auto now = resp.now().seconds();
    EXPECT_GE(next, now);
    EXPECT_LE(next, now + 24 * 3600);
    const auto next_hour = (next % 86400) / 3600;
    EXPECT_TRUE(next_hour == 10 || next_hour == 11) << next_hour;
}

TEST_F(DoorPredictionsTest, RestServesTheSameAsJsonWithItsDefaults) {
    auto res = get("/v1/door-predictions?weekday=2&doorId=3");
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 200) << res->body;
    const auto body = json::parse(res->body);
    EXPECT_EQ(body["model"], "pooled");
    EXPECT_EQ(body["threshold"], 0.5);
    EXPECT_EQ(body["horizonHours"], 12);
    ASSERT_EQ(body["doors"].size(), 1u);
    const auto& door = body["doors"][0];
    EXPECT_EQ(door["doorId"], kLearnedDoor);
    ASSERT_EQ(door["hours"].size(), 24u);
    EXPECT_EQ(door["hours"][10]["hour"], 10);
    EXPECT_EQ(door["hours"][10]["weekday"], 2);
    EXPECT_GT(door["hours"][10]["pOpen"].get<double>(), 0.8);
    EXPECT_GT(door["hours"][10]["uncertainty"].get<double>(), 0.0);

    v1::ListDoorPredictionsRequest req;
    req.set_weekday(2);
    req.set_door_id(kLearnedDoor);
    v1::ListDoorPredictionsResponse grpc_resp;
    ASSERT_TRUE(stub_->ListDoorPredictions(context().get(), req, &grpc_resp).ok());
    EXPECT_DOUBLE_EQ(door["hours"][10]["pOpen"].get<double>(),
                     grpc_resp.doors(0).hours(10).p_open());

    // A time range: hours from start_time rounded down to the hour.
    res = get("/v1/door-predictions?startTime=2030-01-07T09:40:00Z&hours=3&doorId=3");
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 200) << res->body;
    const auto range = json::parse(res->body);
    ASSERT_EQ(range["doors"][0]["hours"].size(), 3u);
    EXPECT_EQ(range["doors"][0]["hours"][0]["startTime"], "2030-01-07T09:00:00Z");
    EXPECT_EQ(range["doors"][0]["hours"][1]["predictedAt"], "2030-01-07T10:30:00Z");
}

TEST_F(DoorPredictionsTest, RestRefusesBadParametersWithAip193AndIsInTheOpenApiDocument) {
    for (const auto& [query, field] : std::vector<std::pair<std::string, std::string>>{
             {"weekday=9", "weekday"},
             {"threshold=-0.5", "threshold"},
             {"hours=500", "hours"},
             {"weekday=2&startTime=2030-01-07T09:00:00Z", "start_time"},
             {"horizonHours=1000", "horizon_hours"}}) {
        auto res = get("/v1/door-predictions?" + query);
        ASSERT_TRUE(res) << query;
        EXPECT_EQ(res->status, 400) << query << ": " << res->body;
        const auto body = json::parse(res->body);
        EXPECT_EQ(body["error"]["status"], "INVALID_ARGUMENT") << query;
        EXPECT_THAT(body["error"]["message"].get<std::string>(), HasSubstr(field)) << query;
    }
    auto res = get("/v1/door-predictions?doorId=999");
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 404) << res->body;

    res = get("/openapi.json");
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 200);
    const auto doc = json::parse(res->body);
    ASSERT_TRUE(doc["paths"].contains("/v1/door-predictions")) << "missing from the OpenAPI document";
    const auto& op = doc["paths"]["/v1/door-predictions"]["get"];
    EXPECT_EQ(op["operationId"], "EnvironmentService_ListDoorPredictions");
    std::set<std::string> params;
    for (const auto& p : op["parameters"]) params.insert(p["name"].get<std::string>());
    EXPECT_EQ(params, (std::set<std::string>{"weekday", "startTime", "hours", "doorId", "threshold",
                                              "horizonHours"}));
    EXPECT_TRUE(doc["components"]["schemas"].contains("roomwise.v1.ListDoorPredictionsResponse"));
}

}  // namespace
}  // namespace roomwise::api::testing
