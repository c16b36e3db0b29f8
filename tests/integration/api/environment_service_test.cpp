#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include "roomwise/v1/environment.grpc.pb.h"
#include "server_env.hpp"

namespace roomwise::api::testing {
namespace {

using ::testing::HasSubstr;

// The default office: 16 rooms with a door each, 3 charging stations.
constexpr int kRooms = 16;
constexpr int kDoors = 16;
constexpr int kStations = 3;
constexpr int kSlotsPerDay = 24;  // slot_minutes = 60

class EnvironmentServiceTest : public ::testing::Test {
protected:
    void SetUp() override {
        stub_ = v1::EnvironmentService::NewStub(ServerEnvironment::get().channel());
    }
    std::unique_ptr<v1::EnvironmentService::Stub> stub_;
};

TEST_F(EnvironmentServiceTest, ListRoomsListsTheSixteenOfficeRooms) {
    v1::ListRoomsResponse resp;
    auto st = stub_->ListRooms(context().get(), {}, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    ASSERT_EQ(resp.rooms_size(), kRooms);
    std::set<int> ids;
    for (const auto& r : resp.rooms()) {
        ids.insert(r.id());
        EXPECT_FALSE(r.name().empty());
        EXPECT_LT(r.x_min(), r.x_max());
        EXPECT_LT(r.y_min(), r.y_max());
    }
    EXPECT_EQ(ids.size(), static_cast<std::size_t>(kRooms));
    const auto& first = *std::find_if(resp.rooms().begin(), resp.rooms().end(),
                                      [](const v1::Room& r) { return r.id() == 1; });
    EXPECT_EQ(first.name(), "Office 1");
    EXPECT_EQ(first.kind(), "office");
}

TEST_F(EnvironmentServiceTest, ListDoorsGivesEachDoorItsRoom) {
    v1::ListDoorsResponse resp;
    auto st = stub_->ListDoors(context().get(), {}, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    ASSERT_EQ(resp.doors_size(), kDoors);
    std::set<int> rooms;
    for (const auto& d : resp.doors()) {
        rooms.insert(d.room_id());
        EXPECT_GT(d.position().x(), 0.0);
    }
    EXPECT_EQ(rooms.size(), static_cast<std::size_t>(kDoors));
}

TEST_F(EnvironmentServiceTest, ListOpenPossibilitiesCoversEveryDoorDayAndSlot) {
    v1::ListOpenPossibilitiesResponse all;
    auto st = stub_->ListOpenPossibilities(context().get(), {}, &all);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(all.possibilities_size(), kDoors * 7 * kSlotsPerDay);
    for (const auto& p : all.possibilities()) {
        EXPECT_GE(p.weekday(), 1);
        EXPECT_LE(p.weekday(), 7);
        EXPECT_GE(p.possibility(), 0.0);
        EXPECT_LE(p.possibility(), 1.0);
    }

    v1::ListOpenPossibilitiesRequest req;
    req.set_weekday(3);
    v1::ListOpenPossibilitiesResponse wednesday;
    st = stub_->ListOpenPossibilities(context().get(), req, &wednesday);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(wednesday.possibilities_size(), kDoors * kSlotsPerDay);
    for (const auto& p : wednesday.possibilities()) EXPECT_EQ(p.weekday(), 3);

    req.set_door_id(5);
    v1::ListOpenPossibilitiesResponse one_door;
    st = stub_->ListOpenPossibilities(context().get(), req, &one_door);
    ASSERT_TRUE(st.ok()) << st.error_message();
    ASSERT_EQ(one_door.possibilities_size(), kSlotsPerDay);
    EXPECT_EQ(one_door.possibilities(0).door_id(), 5);
    EXPECT_EQ(one_door.possibilities(0).start_time(), "00:00:00");
    EXPECT_EQ(one_door.possibilities(0).end_time(), "00:59:59");
}

TEST_F(EnvironmentServiceTest, ListOpenPossibilitiesRejectsWeekdayNine) {
    v1::ListOpenPossibilitiesRequest req;
    req.set_weekday(9);
    v1::ListOpenPossibilitiesResponse resp;
    auto st = stub_->ListOpenPossibilities(context().get(), req, &resp);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("got 9"));
}

// Issue 16 item 7: with --predictor table the prediction is the table's: its possibility, its
// Beta posterior sd, per door and hour of the weekday asked for.
TEST_F(EnvironmentServiceTest, ListDoorPredictionsWithTheTableIsTheTablesPossibility) {
    v1::ListDoorPredictionsRequest req;
    req.set_weekday(3);
    v1::ListDoorPredictionsResponse pred;
    auto st = stub_->ListDoorPredictions(context().get(), req, &pred);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(pred.model(), "table");
    EXPECT_DOUBLE_EQ(pred.threshold(), 0.5);
    EXPECT_EQ(pred.horizon_hours(), 12);
    ASSERT_EQ(pred.doors_size(), kDoors);

    v1::ListOpenPossibilitiesRequest lreq;
    lreq.set_weekday(3);
    v1::ListOpenPossibilitiesResponse table;
    ASSERT_TRUE(stub_->ListOpenPossibilities(context().get(), lreq, &table).ok());
    std::map<std::pair<int, int>, v1::OpenPossibility> by_slot;
    for (const auto& p : table.possibilities()) {
        by_slot[{p.door_id(), std::stoi(p.start_time().substr(0, 2))}] = p;
    }
    int previous_door = 0;
    for (const auto& d : pred.doors()) {
        EXPECT_GT(d.door_id(), previous_door);  // by door id
        previous_door = d.door_id();
        ASSERT_EQ(d.hours_size(), 24);
        for (int h = 0; h < 24; ++h) {
            const auto& hp = d.hours(h);
            EXPECT_EQ(hp.weekday(), 3);
            EXPECT_EQ(hp.hour(), h);
            EXPECT_EQ(hp.predicted_at().seconds(), hp.start_time().seconds() + 1800);
            // The next occurrence: not before the middle of the hour that is now.
            EXPECT_GE(hp.predicted_at().seconds(), pred.now().seconds());
            EXPECT_LT(hp.start_time().seconds(), pred.now().seconds() + 7 * 86400);
            const auto& row = by_slot.at({d.door_id(), h});
            EXPECT_NEAR(hp.p_open(), row.possibility(), 1e-9) << d.door_id() << " " << h;
            const double n = 4.0 + static_cast<double>(row.total());  // --prior-strength 4
            EXPECT_NEAR(hp.uncertainty(),
                        std::sqrt(row.possibility() * (1 - row.possibility()) / (n + 1.0)), 1e-9);
        }
    }
}

TEST_F(EnvironmentServiceTest, ListDoorPredictionsNextLikelyOpenWaitsForADoorJustSeenClosed) {
    const auto now_s = std::chrono::duration_cast<std::chrono::seconds>(
                           std::chrono::system_clock::now().time_since_epoch())
                           .count();
    v1::ReportDoorStatesRequest report;
    report.set_sensor("prediction-test");
    auto* r = report.add_readings();
    r->set_id("6@closed");
    r->set_door_id(6);
    r->mutable_measured_at()->set_seconds(now_s - 30);
    r->set_open(false);
    v1::ReportDoorStatesResponse stored;
    ASSERT_TRUE(stub_->ReportDoorStates(context().get(), report, &stored).ok());
    ASSERT_EQ(stored.stored(), 1);

    v1::ListDoorPredictionsRequest req;
    req.set_threshold(0.01);  // every hour of the table reaches it
    req.set_hours(3);
    v1::ListDoorPredictionsResponse pred;
    auto st = stub_->ListDoorPredictions(context().get(), req, &pred);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_DOUBLE_EQ(pred.threshold(), 0.01);
    std::map<int, v1::DoorPrediction> by_door;
    for (const auto& d : pred.doors()) by_door[d.door_id()] = d;
    ASSERT_EQ(by_door.size(), static_cast<std::size_t>(kDoors));
    // Three hours from the current one.
    ASSERT_EQ(by_door[7].hours_size(), 3);
    EXPECT_EQ(by_door[7].hours(0).start_time().seconds(), pred.now().seconds() / 3600 * 3600);
    // Door 7 (no fresh measurement): likely open now. Door 6 was seen closed 30 s ago: held
    // closed for --expected-observation-hold-s (300 s by default), then the first 5-minute step.
    ASSERT_TRUE(by_door[7].has_next_likely_open());
    EXPECT_EQ(by_door[7].next_likely_open().seconds(), pred.now().seconds());
    ASSERT_TRUE(by_door[6].has_next_likely_open());
    const auto six = by_door[6].next_likely_open().seconds();
    EXPECT_GE(six, now_s - 30 + 300);
    EXPECT_LE(six, now_s - 30 + 300 + 300);
    EXPECT_EQ(six % 300, 0);
}

TEST_F(EnvironmentServiceTest, ListDoorPredictionsNamesTheWrongField) {
    auto expect_invalid = [&](const v1::ListDoorPredictionsRequest& req, const std::string& field) {
        v1::ListDoorPredictionsResponse resp;
        auto st = stub_->ListDoorPredictions(context().get(), req, &resp);
        EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << field;
        EXPECT_THAT(st.error_message(), HasSubstr(field));
    };
    v1::ListDoorPredictionsRequest req;
    req.set_weekday(8);
    expect_invalid(req, "weekday");
    req.set_weekday(2);
    req.mutable_start_time()->set_seconds(1'800'000'000);
    expect_invalid(req, "start_time");
    req.clear_start_time();
    req.set_hours(5);
    expect_invalid(req, "hours");
    req = {};
    req.set_hours(169);
    expect_invalid(req, "hours");
    req = {};
    req.set_threshold(1.5);
    expect_invalid(req, "threshold");
    req = {};
    req.set_horizon_hours(-1);
    expect_invalid(req, "horizon_hours");
    req = {};
    req.mutable_start_time()->set_seconds(-5);
    expect_invalid(req, "start_time");
    req = {};
    req.set_door_id(-2);
    expect_invalid(req, "door_id");
    req = {};
    req.set_door_id(999);
    v1::ListDoorPredictionsResponse resp;
    auto st = stub_->ListDoorPredictions(context().get(), req, &resp);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_THAT(st.error_message(), HasSubstr("999"));
}

TEST_F(EnvironmentServiceTest, ListMeasurementsAnswersAndRejectsANegativePageSize) {
    v1::ListMeasurementsRequest req;
    req.set_page_size(10);
    v1::ListMeasurementsResponse resp;
    auto st = stub_->ListMeasurements(context().get(), req, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_LE(resp.measurements_size(), 10);

    req.set_page_size(-3);
    st = stub_->ListMeasurements(context().get(), req, &resp);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("-3"));
}

// Issue 16 item 5: a building's door log imported through the API, idempotently.
TEST_F(EnvironmentServiceTest, ImportMeasurementsStoresOnceAndNamesEveryRejectedReading) {
    const auto now = std::chrono::duration_cast<std::chrono::seconds>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
    v1::ImportMeasurementsRequest req;
    req.set_source("api-test-door-log");
    auto add = [&](const std::string& id, int door, std::int64_t at_s) {
        auto* r = req.add_readings();
        r->set_id(id);
        r->set_door_id(door);
        r->mutable_measured_at()->set_seconds(at_s);
        r->set_open(true);
    };
    add("1", 3, now - 400 * 86400);  // over a year old: history may be of any age
    add("2", 3, now - 3600);
    add("3", 999, now - 3600);       // no such door
    add("4", 3, now + 86400);        // tomorrow
    v1::ImportMeasurementsResponse resp;
    auto st = stub_->ImportMeasurements(context().get(), req, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(resp.stored(), 2);
    EXPECT_EQ(resp.duplicates(), 0);
    std::map<std::string, std::string> reasons;
    for (const auto& r : resp.rejected()) reasons[r.id()] = r.reason();
    EXPECT_EQ(reasons, (std::map<std::string, std::string>{{"3", "unknown_door"}, {"4", "future"}}));

    v1::ImportMeasurementsResponse again;
    ASSERT_TRUE(stub_->ImportMeasurements(context().get(), req, &again).ok());
    EXPECT_EQ(again.stored(), 0);
    EXPECT_EQ(again.duplicates(), 2);

    v1::ListMeasurementsRequest list;
    list.set_door_id(3);
    list.set_page_size(5000);
    v1::ListMeasurementsResponse listed;
    ASSERT_TRUE(stub_->ListMeasurements(context().get(), list, &listed).ok());
    int imported = 0;
    for (const auto& m : listed.measurements()) {
        if (m.robot_id().empty() && m.measured_at().seconds() == now - 3600) ++imported;
    }
    EXPECT_EQ(imported, 1);

    // The request as a whole: a source and 1..10,000 readings with ids.
    v1::ImportMeasurementsRequest bad = req;
    bad.clear_source();
    EXPECT_EQ(stub_->ImportMeasurements(context().get(), bad, &resp).error_code(),
              grpc::StatusCode::INVALID_ARGUMENT);
    bad = req;
    bad.mutable_readings(1)->clear_id();
    st = stub_->ImportMeasurements(context().get(), bad, &resp);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("readings[1].id"));
    bad.clear_readings();
    EXPECT_EQ(stub_->ImportMeasurements(context().get(), bad, &resp).error_code(),
              grpc::StatusCode::INVALID_ARGUMENT);
}

// Issue 16 item 5: a fixed door sensor reports live door states: admitted like a robot's
// measurements (a reading older than the horizon is too_old), stored once per id.
TEST_F(EnvironmentServiceTest, ReportDoorStatesStoresLiveReadingsOnceAndRefusesOldOnes) {
    const auto now = std::chrono::duration_cast<std::chrono::seconds>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
    v1::ReportDoorStatesRequest req;
    req.set_sensor("api-test-contacts");
    auto add = [&](const std::string& id, int door, std::int64_t at_s, bool open) {
        auto* r = req.add_readings();
        r->set_id(id);
        r->set_door_id(door);
        r->mutable_measured_at()->set_seconds(at_s);
        r->set_open(open);
    };
    add("4@a", 4, now - 120, false);
    add("4@b", 4, now - 60, true);
    add("4@c", 4, now - 400 * 86400, true);  // a sensor does not buffer for a year
    add("4@d", 999, now - 60, true);
    v1::ReportDoorStatesResponse resp;
    auto st = stub_->ReportDoorStates(context().get(), req, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(resp.stored(), 2);
    std::map<std::string, std::string> reasons;
    for (const auto& r : resp.rejected()) reasons[r.id()] = r.reason();
    EXPECT_EQ(reasons,
              (std::map<std::string, std::string>{{"4@c", "too_old"}, {"4@d", "unknown_door"}}));

    v1::ReportDoorStatesResponse again;
    ASSERT_TRUE(stub_->ReportDoorStates(context().get(), req, &again).ok());
    EXPECT_EQ(again.stored(), 0);
    EXPECT_EQ(again.duplicates(), 2);

    v1::ListMeasurementsRequest list;
    list.set_door_id(4);
    list.set_page_size(5000);
    v1::ListMeasurementsResponse listed;
    ASSERT_TRUE(stub_->ListMeasurements(context().get(), list, &listed).ok());
    int from_sensor = 0;
    for (const auto& m : listed.measurements()) {
        if (m.source() == "sensor:api-test-contacts") {
            ++from_sensor;
            EXPECT_TRUE(m.robot_id().empty());
        }
    }
    EXPECT_EQ(from_sensor, 2);

    v1::ListDoorsResponse doors;
    ASSERT_TRUE(stub_->ListDoors(context().get(), {}, &doors).ok());
    for (const auto& d : doors.doors()) {
        if (d.id() == 4) {
            EXPECT_TRUE(d.has_open() && d.open()) << "the newest reading wins";
        }
    }

    v1::ReportDoorStatesRequest bad = req;
    bad.set_sensor("sensor:x");
    st = stub_->ReportDoorStates(context().get(), bad, &resp);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("sensor"));
    // An import may not borrow the sensors' namespace.
    v1::ImportMeasurementsRequest import;
    import.set_source("sensor:api-test-contacts");
    auto* r = import.add_readings();
    r->set_id("4@a");
    r->set_door_id(4);
    r->mutable_measured_at()->set_seconds(now - 120);
    v1::ImportMeasurementsResponse imported;
    st = stub_->ImportMeasurements(context().get(), import, &imported);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("reserved for door sensors"));
}

TEST_F(EnvironmentServiceTest, ListChargingStationsListsThree) {
    v1::ListChargingStationsResponse resp;
    auto st = stub_->ListChargingStations(context().get(), {}, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    ASSERT_EQ(resp.stations_size(), kStations);
    std::set<int> ids;
    for (const auto& s : resp.stations()) ids.insert(s.id());
    EXPECT_EQ(ids, (std::set<int>{1, 2, 3}));
}

TEST_F(EnvironmentServiceTest, UpdateChargingStationStoresAValidStateAndRejectsABadStatus) {
    v1::UpdateChargingStationRequest req;
    req.set_id(3);
    req.set_status(v1::STATION_STATUS_CHARGING);
    req.set_robot_id("station-test-robot");
    req.set_battery_level(42.0);
    req.set_remaining_seconds(600.0);
    v1::ChargingStation out;
    auto st = stub_->UpdateChargingStation(context().get(), req, &out);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(out.id(), 3);
    EXPECT_EQ(out.status(), v1::STATION_STATUS_CHARGING);
    EXPECT_EQ(out.robot_id(), "station-test-robot");
    EXPECT_DOUBLE_EQ(out.battery_level(), 42.0);
    EXPECT_DOUBLE_EQ(out.remaining_seconds(), 600.0);

    v1::UpdateChargingStationRequest bad = req;
    bad.set_status(v1::STATION_STATUS_UNSPECIFIED);
    st = stub_->UpdateChargingStation(context().get(), bad, &out);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("status"));

    bad = req;
    bad.set_battery_level(140.0);
    st = stub_->UpdateChargingStation(context().get(), bad, &out);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(st.error_message(), HasSubstr("140"));

    // Back to free so that charging tests elsewhere see all three stations.
    v1::UpdateChargingStationRequest free;
    free.set_id(3);
    free.set_status(v1::STATION_STATUS_FREE);
    st = stub_->UpdateChargingStation(context().get(), free, &out);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(out.status(), v1::STATION_STATUS_FREE);
    EXPECT_EQ(out.robot_id(), "");
}

TEST_F(EnvironmentServiceTest, UpdateChargingStationOfAnUnknownIdIsNotFound) {
    v1::UpdateChargingStationRequest req;
    req.set_id(99);
    req.set_status(v1::STATION_STATUS_FREE);
    v1::ChargingStation out;
    auto st = stub_->UpdateChargingStation(context().get(), req, &out);
    EXPECT_EQ(st.error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_THAT(st.error_message(), HasSubstr("99"));
}

TEST_F(EnvironmentServiceTest, ListRobotsAnswers) {
    v1::ListRobotsResponse resp;
    auto st = stub_->ListRobots(context().get(), {}, &resp);
    ASSERT_TRUE(st.ok()) << st.error_message();
    for (const auto& r : resp.robots()) EXPECT_FALSE(r.id().empty());
}

TEST_F(EnvironmentServiceTest, GetClockRunsAtSpeedOne) {
    v1::ClockInfo clock;
    auto st = stub_->GetClock(context().get(), {}, &clock);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_DOUBLE_EQ(clock.speed(), 1.0);
}

TEST_F(EnvironmentServiceTest, GetBuildingRunLengthsCoverTheGrid) {
    v1::Building b;
    auto st = stub_->GetBuilding(context().get(), {}, &b);
    ASSERT_TRUE(st.ok()) << st.error_message();
    EXPECT_EQ(b.name(), "Default office");
    EXPECT_GT(b.width(), 0);
    EXPECT_GT(b.height(), 0);
    EXPECT_DOUBLE_EQ(b.resolution(), 0.05);
    ASSERT_EQ(b.occupancy_rle_size() % 2, 0);
    std::int64_t cells = 0;
    std::set<int> values;
    for (int i = 0; i < b.occupancy_rle_size(); i += 2) {
        values.insert(b.occupancy_rle(i));
        EXPECT_GT(b.occupancy_rle(i + 1), 0);
        cells += b.occupancy_rle(i + 1);
    }
    EXPECT_EQ(cells, static_cast<std::int64_t>(b.width()) * b.height());
    EXPECT_TRUE(values.contains(0));
    EXPECT_TRUE(values.contains(100));
    EXPECT_EQ(b.rooms_size(), kRooms);
    EXPECT_EQ(b.doors_size(), kDoors);
    EXPECT_EQ(b.stations_size(), kStations);
}

}  // namespace
}  // namespace roomwise::api::testing
