#pragma once

// The contract every services::MeasurementStore and services::EnvironmentStore keeps
// (docs/architecture.md "Ports"), checked on the in-memory stores (roomwise-whatif runs on
// them) and on PostgreSQL. A Backend:
//   struct Backend {
//       /// Fresh, empty stores over `building` (doors never measured, hourly slots).
//       void make(const domain::Building& building);
//       services::MeasurementStore& measurements();
//       services::EnvironmentStore& environment();
//       /// The doors as the allocation snapshot shows them (status and last update).
//       domain::AllocationSnapshot snapshot();
//       /// A robot's stored battery and connected flag; nullopt when unknown.
//       std::optional<std::pair<double, bool>> robot(const domain::RobotId& id);
//       /// The pseudo-count k the stores learn with.
//       double prior_pseudo_count();
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Memory, MeasurementStoreContract, ::testing::Types<Backend>);

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "domain/open_possibility_learning.hpp"
#include "services/ports/environment_store.hpp"
#include "services/ports/measurement_store.hpp"
#include "task_store_contract.hpp"

namespace roomwise::contract {

template <class Backend>
class MeasurementStoreContract : public ::testing::Test {
protected:
    void SetUp() override { backend_.make(contract_building()); }

    static domain::Measurement m(domain::DoorId door, double t, bool open) {
        domain::Measurement x;
        x.door_id = door;
        x.robot_id = "r1";
        x.measured_at = at(t);
        x.open = open;
        return x;
    }
    std::optional<domain::DoorState> door(domain::DoorId id) {
        for (const auto& d : backend_.snapshot().doors) {
            if (d.door.id == id) return d;
        }
        return std::nullopt;
    }
    Backend backend_;
};

TYPED_TEST_SUITE_P(MeasurementStoreContract);

TYPED_TEST_P(MeasurementStoreContract, IngestStoresKnownDoorsCountsUnknownAndSlots) {
    // Door 1 twice in the 09:00 slot and once at 10:00, door 2 once, door 99 unknown.
    const std::vector<domain::Measurement> batch{this->m(1, 0, true), this->m(1, 60, false),
                                                 this->m(1, 3600, true), this->m(2, 5, false),
                                                 this->m(99, 5, true)};
    auto r = this->backend_.measurements().ingest(batch, at(4000));
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->stored, 4);
    EXPECT_EQ(r->unknown_door, 1);
    EXPECT_EQ(r->slots_updated, 3);
    auto empty = this->backend_.measurements().ingest({}, at(4000));
    ASSERT_TRUE(empty.ok());
    EXPECT_EQ(empty->stored, 0);
}

TYPED_TEST_P(MeasurementStoreContract, DoorStatusFollowsTheNewestMeasurement) {
    ASSERT_TRUE(this->backend_.measurements().ingest(std::vector{this->m(1, 10, true)}, at(11)).ok());
    auto d = this->door(1);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->open, std::optional<bool>(true));
    EXPECT_EQ(d->last_update, std::optional(at(10)));
    // An older measurement arriving late is stored but does not move the status.
    ASSERT_TRUE(this->backend_.measurements().ingest(std::vector{this->m(1, 5, false)}, at(12)).ok());
    d = this->door(1);
    EXPECT_EQ(d->open, std::optional<bool>(true));
    EXPECT_EQ(d->last_update, std::optional(at(10)));
    // Within one batch the newest wins, whatever the order.
    ASSERT_TRUE(this->backend_.measurements()
                    .ingest(std::vector{this->m(1, 30, false), this->m(1, 20, true)}, at(31))
                    .ok());
    d = this->door(1);
    EXPECT_EQ(d->open, std::optional<bool>(false));
    EXPECT_EQ(d->last_update, std::optional(at(30)));
    // Door 2 was never measured.
    EXPECT_EQ(this->door(2)->open, std::nullopt);
}

TYPED_TEST_P(MeasurementStoreContract, ImportedHistoryIsStoredOncePerSourceAndId) {
    const std::vector<services::ImportedMeasurement> batch{
        {"1", 1, at(-7200), true}, {"2", 2, at(-3600), false}, {"3", 99, at(-60), true}};
    auto first = this->backend_.measurements().import_history("log", batch, at(0));
    ASSERT_TRUE(first.ok()) << first.status();
    ASSERT_EQ(first->size(), 2u);  // the unknown door is skipped
    EXPECT_EQ((*first)[0].source_id, "1");
    auto again = this->backend_.measurements().import_history("log", batch, at(1));
    ASSERT_TRUE(again.ok());
    EXPECT_TRUE(again->empty());
    // Another source may use the same ids.
    auto other = this->backend_.measurements().import_history(
        "badge", std::vector<services::ImportedMeasurement>{{"1", 1, at(-10), false}}, at(2));
    ASSERT_TRUE(other.ok());
    EXPECT_EQ(other->size(), 1u);
    EXPECT_EQ(this->door(1)->open, std::optional<bool>(false));
}

TYPED_TEST_P(MeasurementStoreContract, HeartbeatsChangeOnlyKnownRobots) {
    auto& env = this->backend_.environment();
    const std::vector<services::RobotHeartbeat> beats{{"r1", 80.0, {1, 2, 0}},
                                                      {"r2", 70.0, {3, 4, 0}}};
    auto none = env.update_heartbeats(beats, at(0));
    ASSERT_TRUE(none.ok());
    EXPECT_EQ(*none, 0);
    EXPECT_EQ(this->backend_.robot("r1"), std::nullopt);
    ASSERT_TRUE(env.upsert_robot("r1", 90.0, {1, 1, 0}, false, at(1)).ok());
    EXPECT_EQ(this->backend_.robot("r1"), std::optional(std::pair(90.0, false)));
    auto one = env.update_heartbeats(beats, at(2));
    ASSERT_TRUE(one.ok());
    EXPECT_EQ(*one, 1);
    EXPECT_EQ(this->backend_.robot("r1"), std::optional(std::pair(80.0, true)));
    EXPECT_EQ(this->backend_.robot("r2"), std::nullopt);
}

TYPED_TEST_P(MeasurementStoreContract, StaleConnectedRobotsAreMarkedDisconnected) {
    auto& env = this->backend_.environment();
    ASSERT_TRUE(env.upsert_robot("old", 50.0, {1, 1, 0}, true, at(1)).ok());
    ASSERT_TRUE(env.upsert_robot("fresh", 60.0, {2, 2, 0}, true, at(10)).ok());
    ASSERT_TRUE(env.upsert_robot("gone", 70.0, {3, 3, 0}, false, at(1)).ok());
    EXPECT_EQ(env.mark_stale_robots_disconnected(at(5)), 1);
    EXPECT_EQ(this->backend_.robot("old"), std::optional(std::pair(50.0, false)));
    EXPECT_EQ(this->backend_.robot("fresh"), std::optional(std::pair(60.0, true)));
    EXPECT_EQ(env.mark_stale_robots_disconnected(at(5)), 0);
}

TYPED_TEST_P(MeasurementStoreContract, ListMeasurementsWalksByIdAndFilters) {
    auto& store = this->backend_.measurements();
    auto r2 = this->m(2, 20, false);
    r2.robot_id = "r2";
    ASSERT_TRUE(store
                    .ingest(std::vector{this->m(1, 10, true), r2, this->m(1, 30, false),
                                        this->m(99, 5, true)},
                            at(40))
                    .ok());
    ASSERT_TRUE(
        store
            .import_history(
                "log", std::vector<services::ImportedMeasurement>{{"a", 1, at(-100), true}}, at(50))
            .ok());
    std::vector<std::int64_t> ids;
    std::string token;
    for (int pages = 0; pages < 10; ++pages) {
        auto page = store.list_measurements({}, 3, token);
        ASSERT_TRUE(page.ok()) << page.status();
        EXPECT_LE(page->measurements.size(), 3U);
        for (const auto& x : page->measurements) ids.push_back(x.id);
        token = page->next_page_token;
        if (token.empty()) break;
    }
    ASSERT_EQ(ids.size(), 4U);  // the unknown door was never stored
    EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
    EXPECT_EQ(std::set<std::int64_t>(ids.begin(), ids.end()).size(), 4U);
    auto all = store.list_measurements({}, 0, "");
    ASSERT_TRUE(all.ok());
    ASSERT_EQ(all->measurements.size(), 4U);
    EXPECT_TRUE(all->next_page_token.empty());
    const auto& first = all->measurements[0];
    EXPECT_EQ(first.door_id, 1);
    EXPECT_EQ(first.robot_id, std::optional<std::string>("r1"));
    EXPECT_EQ(first.measured_at, at(10));
    EXPECT_TRUE(first.open);
    EXPECT_EQ(first.received_at, std::optional(at(40)));
    EXPECT_EQ(first.source, std::nullopt);
    const auto& imported = all->measurements[3];
    EXPECT_EQ(imported.source, std::optional<std::string>("log"));
    EXPECT_EQ(imported.robot_id, std::nullopt);
    const auto count = [&](const services::MeasurementFilter& f) {
        auto page = store.list_measurements(f, 0, "");
        EXPECT_TRUE(page.ok()) << page.status();
        return page.ok() ? page->measurements.size() : 0U;
    };
    services::MeasurementFilter door1;
    door1.door_id = 1;
    EXPECT_EQ(count(door1), 3U);
    services::MeasurementFilter by_r2;
    by_r2.robot_id = "r2";
    EXPECT_EQ(count(by_r2), 1U);
    services::MeasurementFilter since;
    since.measured_since = at(20);
    EXPECT_EQ(count(since), 2U);
    EXPECT_TRUE(absl::IsInvalidArgument(store.list_measurements({}, -1, "").status()));
    EXPECT_TRUE(absl::IsInvalidArgument(store.list_measurements({}, 1, "m1:nonsense").status()));
}

TYPED_TEST_P(MeasurementStoreContract, OpenPossibilitiesAreLearnedPerUtcSlot) {
    // 2020-06-01 is a Monday: at(0) is Monday 09:00 UTC. Door 1's prior is 0.8.
    const double k = this->backend_.prior_pseudo_count();
    const std::vector<domain::Measurement> batch{
        this->m(1, 0, true), this->m(1, 3599.5, false),  // Monday 09:00-10:00
        this->m(1, 3600, true),                          // Monday 10:00
        this->m(1, -9 * 3600 - 0.5, false),              // Sunday 23:59:59.5
        this->m(1, -9 * 3600, true)};                    // Monday 00:00:00
    ASSERT_TRUE(this->backend_.measurements().ingest(batch, at(4000)).ok());
    auto& env = this->backend_.environment();
    services::OpenPossibilityFilter monday1;
    monday1.door_id = 1;
    monday1.iso_weekday = 1;
    const auto rows = env.list_open_possibilities(monday1);
    ASSERT_EQ(rows.size(), 24U);  // hourly slots
    for (std::size_t h = 0; h < rows.size(); ++h) {
        const auto& r = rows[h];
        EXPECT_EQ(r.door_id, 1);
        EXPECT_EQ(r.iso_weekday, 1);
        EXPECT_EQ(r.slot_start, std::chrono::hours(h));
        EXPECT_EQ(r.slot_end, std::chrono::hours(h + 1));
        EXPECT_DOUBLE_EQ(r.init_possibility, 0.8);
        const long opened = h == 9 ? 1 : h == 10 ? 1 : h == 0 ? 1 : 0;
        const long total = h == 9 ? 2 : h == 10 ? 1 : h == 0 ? 1 : 0;
        EXPECT_EQ(r.opened, opened) << h;
        EXPECT_EQ(r.total, total) << h;
        EXPECT_DOUBLE_EQ(r.possibility,
                         total == 0 ? 0.8 : domain::learned_possibility(0.8, opened, total, k))
            << h;
    }
    services::OpenPossibilityFilter sunday;
    sunday.door_id = 1;
    sunday.iso_weekday = 7;
    const auto sun = env.list_open_possibilities(sunday);
    ASSERT_EQ(sun.size(), 24U);
    EXPECT_EQ(sun[23].total, 1);
    EXPECT_EQ(sun[23].opened, 0);
    EXPECT_DOUBLE_EQ(sun[23].possibility, domain::learned_possibility(0.8, 0, 1, k));
    // Every door, weekday and slot without a filter, ordered; door 2 never measured.
    const auto everything = env.list_open_possibilities({});
    ASSERT_EQ(everything.size(), 2U * 7U * 24U);
    EXPECT_EQ(everything.front().door_id, 1);
    EXPECT_EQ(everything.back().door_id, 2);
    EXPECT_EQ(everything.back().iso_weekday, 7);
    EXPECT_EQ(everything.back().slot_start, std::chrono::hours(23));
    EXPECT_DOUBLE_EQ(everything.back().possibility, 0.3);
}

TYPED_TEST_P(MeasurementStoreContract, EnvironmentListsRoomsDoorsStationsAndRobots) {
    auto& env = this->backend_.environment();
    const auto rooms = env.list_rooms();
    ASSERT_EQ(rooms.size(), 2U);
    EXPECT_EQ(rooms[0].id, 1);
    EXPECT_EQ(rooms[1].name, "meeting");
    EXPECT_DOUBLE_EQ(rooms[1].x_min_m, 10.0);
    ASSERT_TRUE(this->backend_.measurements().ingest(std::vector{this->m(2, 7, true)}, at(8)).ok());
    const auto doors = env.list_doors();
    ASSERT_EQ(doors.size(), 2U);
    EXPECT_EQ(doors[0].door.id, 1);
    EXPECT_EQ(doors[0].open, std::nullopt);
    EXPECT_EQ(doors[1].door.id, 2);
    EXPECT_EQ(doors[1].open, std::optional<bool>(true));
    EXPECT_EQ(doors[1].last_update, std::optional(at(7)));
    EXPECT_DOUBLE_EQ(doors[1].door.init_open_possibility, 0.3);
    EXPECT_FALSE(doors[1].is_used);
    auto stations = env.list_stations();
    ASSERT_EQ(stations.size(), 1U);
    EXPECT_EQ(stations[0].status, domain::StationStatus::kFree);
    ASSERT_TRUE(env.upsert_robot("r2", 55.0, {4, 5, 0.5}, true, at(3)).ok());
    ASSERT_TRUE(env.upsert_robot("r1", 65.0, {1, 2, 0}, false, at(2)).ok());
    const auto robots = env.list_robots();
    ASSERT_EQ(robots.size(), 2U);
    EXPECT_EQ(robots[0].id, "r1");
    EXPECT_EQ(robots[0].battery_pct, std::optional(65.0));
    EXPECT_FALSE(robots[0].connected);
    EXPECT_EQ(robots[0].last_seen, std::optional(at(2)));
    ASSERT_TRUE(robots[1].pose.has_value());
    EXPECT_DOUBLE_EQ(robots[1].pose->y_m, 5.0);
    EXPECT_DOUBLE_EQ(robots[1].pose->yaw_rad, 0.5);
    EXPECT_TRUE(robots[1].connected);
}

TYPED_TEST_P(MeasurementStoreContract, RobotFactsheetsAreStoredWholeForKnownRobots) {
    auto& env = this->backend_.environment();
    domain::RobotFactsheet f;
    f.protocol = "VDA 5050";
    f.protocol_version = "2.1.0";
    f.manufacturer = "acme";
    f.serial_number = "sn-1";
    f.series_name = "carrier \"X\", {big}";  // quotes, braces and commas survive
    f.series_description = "";
    f.agv_kinematic = "DIFF";
    f.agv_class = "CARRIER";
    f.max_speed_mps = 1.25;
    f.max_load_kg = 0.0;
    f.localization_types = {"NATURAL", "RFID"};
    f.navigation_types = {};
    f.supported_actions = {"roomwise.senseDoor", "a,b", "back\\slash", "NULL", ""};
    f.received_at = at(7);
    // Unknown robot: nothing stored.
    EXPECT_TRUE(absl::IsNotFound(env.set_robot_factsheet("r1", f)));
    ASSERT_TRUE(env.upsert_robot("r1", 65.0, {1, 2, 0}, true, at(2)).ok());
    ASSERT_TRUE(env.upsert_robot("r2", 55.0, {4, 5, 0.5}, true, at(3)).ok());
    ASSERT_TRUE(env.list_robots().at(0).factsheet == std::nullopt);
    ASSERT_TRUE(env.set_robot_factsheet("r1", f).ok());
    auto robots = env.list_robots();
    ASSERT_EQ(robots.size(), 2U);
    ASSERT_TRUE(robots[0].factsheet.has_value());
    EXPECT_EQ(*robots[0].factsheet, f);
    EXPECT_EQ(robots[1].factsheet, std::nullopt);  // r2 never sent one
    // Presence writes leave it alone.
    ASSERT_TRUE(env.upsert_robot("r1", 60.0, {1, 2, 0}, false, at(9)).ok());
    const std::vector<services::RobotHeartbeat> beats{{"r1", 59.0, {1, 2, 0}}};
    ASSERT_TRUE(env.update_heartbeats(beats, at(10)).ok());
    EXPECT_EQ(env.list_robots().at(0).factsheet, std::optional(f));
    // A new one replaces it whole (an absent speed stays absent).
    domain::RobotFactsheet g;
    g.protocol = "VDA 5050";
    g.manufacturer = "acme";
    g.serial_number = "sn-1";
    g.agv_kinematic = "OMNI";
    g.received_at = at(20);
    ASSERT_TRUE(env.set_robot_factsheet("r1", g).ok());
    robots = env.list_robots();
    EXPECT_EQ(robots.at(0).factsheet, std::optional(g));
    EXPECT_EQ(robots.at(0).factsheet->max_speed_mps, std::nullopt);
    EXPECT_TRUE(robots.at(0).factsheet->supported_actions.empty());
}

TYPED_TEST_P(MeasurementStoreContract, StationStatesAreCheckedAndStored) {
    auto& env = this->backend_.environment();
    using domain::StationStatus;
    ASSERT_TRUE(env.update_station_state(1, StationStatus::kCharging, "r1", 42.0,
                                         domain::Seconds(90), at(1))
                    .ok());
    auto st = env.list_stations().at(0);
    EXPECT_EQ(st.status, StationStatus::kCharging);
    EXPECT_EQ(st.robot_id, std::optional<std::string>("r1"));
    EXPECT_DOUBLE_EQ(st.battery_level_pct, 42.0);
    EXPECT_DOUBLE_EQ(st.remaining.count(), 90.0);
    EXPECT_TRUE(absl::IsNotFound(
        env.update_station_state(9, StationStatus::kFree, std::nullopt, 0, {}, at(2))));
    EXPECT_TRUE(absl::IsInvalidArgument(
        env.update_station_state(1, StationStatus::kFree, "r1", 0, {}, at(2))));
    EXPECT_TRUE(absl::IsInvalidArgument(
        env.update_station_state(1, StationStatus::kCharging, std::nullopt, 0, {}, at(2))));
    EXPECT_TRUE(absl::IsInvalidArgument(
        env.update_station_state(1, StationStatus::kCharging, "r1", 101.0, {}, at(2))));
    EXPECT_TRUE(absl::IsInvalidArgument(env.update_station_state(
        1, StationStatus::kCharging, "r1", 50.0, domain::Seconds(-1), at(2))));
    st = env.list_stations().at(0);  // the refused states changed nothing
    EXPECT_EQ(st.robot_id, std::optional<std::string>("r1"));
    EXPECT_DOUBLE_EQ(st.battery_level_pct, 42.0);
    ASSERT_TRUE(env.update_station_state(1, StationStatus::kFree, std::nullopt, 0, {}, at(3)).ok());
    EXPECT_EQ(env.list_stations().at(0).status, StationStatus::kFree);
}

REGISTER_TYPED_TEST_SUITE_P(
    MeasurementStoreContract, IngestStoresKnownDoorsCountsUnknownAndSlots,
    DoorStatusFollowsTheNewestMeasurement, ImportedHistoryIsStoredOncePerSourceAndId,
    HeartbeatsChangeOnlyKnownRobots, StaleConnectedRobotsAreMarkedDisconnected,
    ListMeasurementsWalksByIdAndFilters, OpenPossibilitiesAreLearnedPerUtcSlot,
    EnvironmentListsRoomsDoorsStationsAndRobots, RobotFactsheetsAreStoredWholeForKnownRobots,
    StationStatesAreCheckedAndStored);

}  // namespace roomwise::contract
