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
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Memory, MeasurementStoreContract, ::testing::Types<Backend>);

#include <gtest/gtest.h>

#include <vector>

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

REGISTER_TYPED_TEST_SUITE_P(MeasurementStoreContract, IngestStoresKnownDoorsCountsUnknownAndSlots,
                            DoorStatusFollowsTheNewestMeasurement,
                            ImportedHistoryIsStoredOncePerSourceAndId,
                            HeartbeatsChangeOnlyKnownRobots,
                            StaleConnectedRobotsAreMarkedDisconnected);

}  // namespace roomwise::contract
