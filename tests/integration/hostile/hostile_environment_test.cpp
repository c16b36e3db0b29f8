// Hostile input to the environment and weights APIs: unknown door/station/robot ids, battery
// values out of range, non-finite weights.
#include <google/protobuf/util/message_differencer.h>

#include <cmath>
#include <limits>

#include "hostile_fixture.hpp"

namespace roomwise::api::testing {
namespace {

using Code = grpc::StatusCode;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class HostileEnvironmentTest : public HostileTest {
protected:
    v1::ListChargingStationsResponse stations() {
        v1::ListChargingStationsResponse r;
        EXPECT_TRUE(env_->ListChargingStations(context().get(), {}, &r).ok());
        return r;
    }
    grpc::Status update_station(std::int32_t id, v1::StationStatus status, double battery,
                                double remaining, const std::string& robot = "") {
        v1::UpdateChargingStationRequest req;
        req.set_id(id);
        req.set_status(status);
        req.set_battery_level(battery);
        req.set_remaining_seconds(remaining);
        req.set_robot_id(robot);
        v1::ChargingStation out;
        return env_->UpdateChargingStation(context().get(), req, &out);
    }
};

bool same(const google::protobuf::Message& a, const google::protobuf::Message& b) {
    return google::protobuf::util::MessageDifferencer::Equals(a, b);
}

TEST_F(HostileEnvironmentTest, StationBatteryOutOfRangeAndUnknownStationsAreRejected) {
    const auto before = stations();
    ASSERT_GT(before.stations_size(), 0);
    const int id = before.stations(0).id();
    for (double b : {kNaN, kInf, -kInf, -0.5, 100.5, 1e308, -1e308}) {
        expect_grpc_error(update_station(id, v1::STATION_STATUS_FREE, b, 0), Code::INVALID_ARGUMENT,
                          "battery_level");
    }
    for (double s : {kNaN, kInf, -1.0}) {
        expect_grpc_error(update_station(id, v1::STATION_STATUS_FREE, 50, s),
                          Code::INVALID_ARGUMENT, "remaining_seconds");
    }
    expect_grpc_error(update_station(id, static_cast<v1::StationStatus>(42), 50, 0),
                      Code::INVALID_ARGUMENT, "42");
    expect_grpc_error(update_station(id, v1::STATION_STATUS_UNSPECIFIED, 50, 0),
                      Code::INVALID_ARGUMENT, "status");
    for (int unknown :
         {0, -1, 9999, std::numeric_limits<int>::max(), std::numeric_limits<int>::min()}) {
        expect_grpc_error(update_station(unknown, v1::STATION_STATUS_FREE, 50, 0), Code::NOT_FOUND,
                          std::to_string(unknown));
    }
    // A robot id with a NUL or over 128 characters is no robot id.
    expect_grpc_error(
        update_station(id, v1::STATION_STATUS_CHARGING, 50, 10, std::string("r\0x", 3)),
        Code::INVALID_ARGUMENT, "robot_id");
    expect_grpc_error(
        update_station(id, v1::STATION_STATUS_CHARGING, 50, 10, std::string(200, 'r')),
        Code::INVALID_ARGUMENT, "robot_id");
    // The same over HTTP, with JSON's spellings of non-finite numbers.
    const std::string path = "/v1/charging-stations/" + std::to_string(id) + ":update";
    for (const std::string b : {R"("NaN")", R"("Infinity")", "-1", "101", "1e308"}) {
        expect_http_error(
            http_post(path, R"({"status":"STATION_STATUS_FREE","batteryLevel":)" + b + "}"), 400,
            "INVALID_ARGUMENT", "battery_level");
    }
    expect_http_error(http_post("/v1/charging-stations/9999:update",
                                R"({"status":"STATION_STATUS_FREE","batteryLevel":50})"),
                      404, "NOT_FOUND", "9999");
    expect_http_error(http_post("/v1/charging-stations/abc:update", "{}"), 404, "NOT_FOUND", "abc");
    EXPECT_TRUE(same(stations(), before)) << "a rejected update changed a station";
    expect_still_serving();
}

TEST_F(HostileEnvironmentTest, UnknownAndNegativeDoorIdsAndBadFilters) {
    v1::ListOpenPossibilitiesRequest req;
    v1::ListOpenPossibilitiesResponse resp;
    req.set_door_id(-1);
    expect_grpc_error(env_->ListOpenPossibilities(context().get(), req, &resp),
                      Code::INVALID_ARGUMENT, "door_id");
    req.set_door_id(99999);  // no such door: an empty answer, not an error
    ASSERT_TRUE(env_->ListOpenPossibilities(context().get(), req, &resp).ok());
    EXPECT_EQ(resp.possibilities_size(), 0);
    req.set_door_id(0);
    for (int d : {-1, 8, 1000, std::numeric_limits<int>::min()}) {
        req.set_weekday(d);
        expect_grpc_error(env_->ListOpenPossibilities(context().get(), req, &resp),
                          Code::INVALID_ARGUMENT, "weekday");
    }
    v1::ListMeasurementsRequest m;
    v1::ListMeasurementsResponse mr;
    m.set_door_id(-3);
    expect_grpc_error(env_->ListMeasurements(context().get(), m, &mr), Code::INVALID_ARGUMENT,
                      "door_id");
    m.set_door_id(0);
    for (const std::string& tok : {std::string("'; DROP TABLE measurements; --"),
                                   std::string(1 << 20, 'A'), std::string("\0", 1)}) {
        m.set_page_token(tok);
        auto st = env_->ListMeasurements(context().get(), m, &mr);
        expect_grpc_error(st, Code::INVALID_ARGUMENT, "page_token");
        EXPECT_LT(st.error_message().size(), 1000u);
    }
    expect_http_error(http_get("/v1/open-possibilities?doorId=-1"), 400, "INVALID_ARGUMENT",
                      "door_id");
    expect_http_error(http_get("/v1/open-possibilities?weekday=1e1"), 400, "INVALID_ARGUMENT",
                      "1e1");
    expect_http_error(http_get("/v1/measurements?doorId=%27%20OR%201%3D1"), 400, "INVALID_ARGUMENT",
                      "");
    expect_http_error(http_get("/v1/measurements?pageToken=%00"), 400, "INVALID_ARGUMENT",
                      "page_token");
    expect_still_serving();
}

TEST_F(HostileEnvironmentTest, NonFiniteOrOutOfRangeWeightsAreRejectedAndNotStored) {
    v1::Weights before;
    ASSERT_TRUE(weights_->GetWeights(context().get(), {}, &before).ok());
    auto update = [&](auto mutate) {
        v1::UpdateWeightsRequest req;
        *req.mutable_weights() = before;
        mutate(req.mutable_weights());
        v1::Weights out;
        return weights_->UpdateWeights(context().get(), req, &out);
    };
    for (double v : {kNaN, kInf, -kInf, -1.0, -1e308}) {
        expect_grpc_error(update([&](v1::Weights* w) { w->mutable_execute()->set_battery(v); }),
                          Code::INVALID_ARGUMENT, "execute.battery");
        expect_grpc_error(update([&](v1::Weights* w) { w->mutable_station()->set_time(v); }),
                          Code::INVALID_ARGUMENT, "station.time");
    }
    for (double v : {kNaN, -0.1, 100.1, 1e308}) {
        expect_grpc_error(
            update([&](v1::Weights* w) { w->mutable_thresholds()->set_charging_battery(v); }),
            Code::INVALID_ARGUMENT, "charging_battery");
        expect_grpc_error(
            update([&](v1::Weights* w) { w->mutable_thresholds()->set_reserve_battery(v); }),
            Code::INVALID_ARGUMENT, "reserve_battery");
    }
    expect_http_error(http_put("/v1/weights", R"({"execute":{"battery":"NaN"}})"), 400,
                      "INVALID_ARGUMENT", "execute.battery");
    expect_http_error(http_put("/v1/weights", R"({"thresholds":{"chargeTarget":1e999}})"), 400,
                      "INVALID_ARGUMENT", "JSON");
    expect_http_error(http_put("/v1/weights", R"({"execute":{"battery":[1,2]}})"), 400,
                      "INVALID_ARGUMENT", "");
    v1::Weights after;
    ASSERT_TRUE(weights_->GetWeights(context().get(), {}, &after).ok());
    EXPECT_TRUE(same(after, before)) << "a rejected update changed the weights";
    expect_still_serving();
}

}  // namespace
}  // namespace roomwise::api::testing
