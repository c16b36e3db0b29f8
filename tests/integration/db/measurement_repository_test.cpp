#include "db/measurement_repository.hpp"

#include <chrono>
#include <map>
#include <tuple>

#include "db/building_repository.hpp"
#include "db/environment_repository.hpp"
#include "domain/open_possibility_learning.hpp"
#include "pg_fixture.hpp"

namespace roomwise::db::testing {
namespace {

class MeasurementRepositoryTest : public PgTest {
protected:
    void SetUp() override {
        PgTest::SetUp();
        ASSERT_TRUE(BuildingRepository(pool()).load_building(small_building()).ok());
    }
    static domain::Measurement m(domain::DoorId door, double t, bool open) {
        return {0, door, "r1", at(t), open, std::nullopt};
    }
};

TEST_F(MeasurementRepositoryTest, IngestUpdatesPossibilitiesPerFormula) {
    MeasurementRepository repo(pool());
    // Monday 09:00-10:00 UTC: door 1 seen open 3 of 4 times; one at 10:00 belongs to the next slot.
    const std::vector<domain::Measurement> batch = {m(1, 10, true),    m(1, 20, true),
                                                    m(1, 30, false),   m(1, 40, true),
                                                    m(1, 3600, false), m(42, 50, true)};
    auto r = repo.ingest(batch, at(100));
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->stored, 5);
    EXPECT_EQ(r->unknown_door, 1);
    EXPECT_EQ(r->slots_updated, 2);

    EnvironmentRepository env(pool());
    auto slots = env.list_open_possibilities({1, 1});
    EXPECT_EQ(slots[9].opened, 3);
    EXPECT_EQ(slots[9].total, 4);
    EXPECT_DOUBLE_EQ(slots[9].possibility, domain::learned_possibility(0.8, 3, 4, 4.0));
    EXPECT_DOUBLE_EQ(slots[10].possibility, domain::learned_possibility(0.8, 0, 1, 4.0));
    EXPECT_DOUBLE_EQ(slots[8].possibility, 0.8);

    // A second batch accumulates; a custom k is honoured.
    MeasurementRepository k2(pool(), {std::chrono::minutes(60), 2.0});
    ASSERT_TRUE(k2.ingest_one(m(1, 50, false), at(101)).ok());
    slots = env.list_open_possibilities({1, 1});
    EXPECT_EQ(slots[9].total, 5);
    EXPECT_DOUBLE_EQ(slots[9].possibility, domain::learned_possibility(0.8, 3, 5, 2.0));

    // Door status follows the newest measurement, not the latest to arrive.
    const auto doors = env.list_doors();
    EXPECT_EQ(doors[0].open, false);
    EXPECT_EQ(doors[0].last_update, at(3600));
    EXPECT_FALSE(doors[1].open);
    EXPECT_FALSE(doors[1].last_update);
}

// Issue 15 item 5: the table keeps the counts; which slot a measurement counts in
// (domain::week_slot_of) and the possibility of the counts (domain::learned_possibility) are
// computed once, in C++. Every slot a batch touches must hold the formula of its counts, at the
// UTC midnight and weekday boundaries too and for a measurement arriving weeks late.
TEST_F(MeasurementRepositoryTest, EveryTouchedSlotHoldsTheFormulaOfItsCounts) {
    using namespace std::chrono;
    constexpr double kK = 3.0;
    MeasurementRepository repo(pool(), {minutes(60), kK});
    const auto monday_midnight = at(-9 * 3600);  // at(0) is Monday 09:00 UTC
    const auto mt = [](domain::DoorId door, domain::Timestamp t, bool open) {
        return domain::Measurement{0, door, "r1", t, open, std::nullopt};
    };
    const std::vector<domain::Measurement> batch = {
        mt(1, monday_midnight - microseconds(1), true),  // Sunday 23:59:59.999999
        mt(1, monday_midnight, false),                   // Monday 00:00:00
        mt(1, monday_midnight + milliseconds(500), true),
        mt(1, monday_midnight + hours(24) - seconds(1), false),  // Monday 23:59:59
        mt(1, monday_midnight + hours(24), true),                // Tuesday 00:00:00
        mt(2, monday_midnight - minutes(30), true)};             // Sunday 23:30
    auto r = repo.ingest(batch, at(0));
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->slots_updated, 5);
    // An old measurement arriving late: the same Sunday slot four weeks earlier.
    auto late = repo.ingest(std::vector{mt(1, monday_midnight - days(28) - milliseconds(1), false)},
                            at(10));
    ASSERT_TRUE(late.ok()) << late.status();
    EXPECT_EQ(late->slots_updated, 1);

    const std::map<std::tuple<int, int, long>, std::pair<long, long>> expected = {
        // (door, weekday, slot start h) -> (opened, total)
        {{1, 7, 23}, {1, 2}},
        {{1, 1, 0}, {1, 2}},
        {{1, 1, 23}, {0, 1}},
        {{1, 2, 0}, {1, 1}},
        {{2, 7, 23}, {1, 1}}};
    int touched = 0;
    for (const auto& row : EnvironmentRepository(pool()).list_open_possibilities({})) {
        const auto key =
            std::tuple(row.door_id, row.iso_weekday, static_cast<long>(row.slot_start / hours(1)));
        const auto it = expected.find(key);
        if (it == expected.end()) {
            EXPECT_EQ(row.total, 0) << row.door_id << " " << row.iso_weekday;
            EXPECT_DOUBLE_EQ(row.possibility, row.init_possibility);
            continue;
        }
        ++touched;
        EXPECT_EQ(row.opened, it->second.first) << row.door_id << " " << row.iso_weekday;
        EXPECT_EQ(row.total, it->second.second) << row.door_id << " " << row.iso_weekday;
        EXPECT_DOUBLE_EQ(row.possibility, domain::learned_possibility(row.init_possibility,
                                                                      row.opened, row.total, kK));
    }
    EXPECT_EQ(touched, 5);
}

// Slots are computed by the repository, so a repository with other slot lengths than the
// table's is refused (nothing stored) rather than learning nothing unnoticed.
TEST_F(MeasurementRepositoryTest, SlotsOfAnotherLengthAreRefusedAndNothingIsStored) {
    MeasurementRepository half_hours(pool(), {std::chrono::minutes(30), 4.0});
    auto r = half_hours.ingest(std::vector{m(1, 1800, true)}, at(1900));  // 09:30: no such row
    EXPECT_TRUE(absl::IsFailedPrecondition(r.status())) << r.status();
    EXPECT_TRUE(MeasurementRepository(pool()).list_measurements({}, 10, "")->measurements.empty());
    EXPECT_FALSE(EnvironmentRepository(pool()).list_doors()[0].open.has_value());
}

TEST_F(MeasurementRepositoryTest, ListIsPaged) {
    MeasurementRepository repo(pool());
    std::vector<domain::Measurement> batch;
    for (int i = 0; i < 7; ++i) batch.push_back(m(1 + i % 2, i, i % 3 == 0));
    ASSERT_TRUE(repo.ingest(batch, at(10)).ok());
    std::string token;
    std::vector<domain::Measurement> all;
    do {
        auto page = repo.list_measurements({}, 3, token);
        ASSERT_TRUE(page.ok()) << page.status();
        all.insert(all.end(), page->measurements.begin(), page->measurements.end());
        token = page->next_page_token;
    } while (!token.empty());
    ASSERT_EQ(all.size(), 7u);
    EXPECT_EQ(all[3].measured_at, at(3));
    EXPECT_EQ(all[3].received_at, at(10));
    EXPECT_EQ(all[3].robot_id, "r1");
    EXPECT_EQ(repo.list_measurements({2}, 0, "")->measurements.size(), 3u);
}

// The predictor's rebuild reads only its history window (--predictor-history-days).
TEST_F(MeasurementRepositoryTest, ListFiltersByMeasuredSince) {
    MeasurementRepository repo(pool());
    std::vector<domain::Measurement> batch;
    for (int i = 0; i < 6; ++i) batch.push_back(m(1, i, true));
    ASSERT_TRUE(repo.ingest(batch, at(10)).ok());
    MeasurementFilter since;
    since.measured_since = at(4);
    auto page = repo.list_measurements(since, 1, "");
    ASSERT_TRUE(page.ok()) << page.status();
    ASSERT_EQ(page->measurements.size(), 1u);
    EXPECT_EQ(page->measurements[0].measured_at, at(4));
    auto rest = repo.list_measurements(since, 10, page->next_page_token);
    ASSERT_TRUE(rest.ok());
    ASSERT_EQ(rest->measurements.size(), 1u);
    EXPECT_EQ(rest->measurements[0].measured_at, at(5));
    EXPECT_TRUE(rest->next_page_token.empty());
}

// Issue 14: ListMeasurements with robot_id answered UNIMPLEMENTED.
TEST_F(MeasurementRepositoryTest, ListFiltersByTheRelayingRobot) {
    MeasurementRepository repo(pool());
    std::vector<domain::Measurement> batch;
    for (int i = 0; i < 6; ++i) {
        auto x = m(1 + i % 2, i, true);
        x.robot_id = i < 4 ? std::optional<std::string>("r" + std::to_string(i % 2)) : std::nullopt;
        batch.push_back(x);
    }
    ASSERT_TRUE(repo.ingest(batch, at(10)).ok());
    MeasurementFilter r0;
    r0.robot_id = "r0";
    auto page = repo.list_measurements(r0, 1, "");
    ASSERT_TRUE(page.ok()) << page.status();
    ASSERT_EQ(page->measurements.size(), 1u);
    EXPECT_EQ(page->measurements[0].robot_id, "r0");
    auto rest = repo.list_measurements(r0, 10, page->next_page_token);
    ASSERT_TRUE(rest.ok());
    ASSERT_EQ(rest->measurements.size(), 1u);
    EXPECT_EQ(rest->measurements[0].robot_id, "r0");
    EXPECT_EQ(rest->measurements[0].measured_at, at(2));
    r0.door_id = 2;
    EXPECT_TRUE(repo.list_measurements(r0, 10, "")->measurements.empty());
    MeasurementFilter nobody;
    nobody.robot_id = "nobody";
    EXPECT_TRUE(repo.list_measurements(nobody, 10, "")->measurements.empty());
}

// Issue 16: imported history is stored once per (source, id), across calls and repository
// instances (a restart), and feeds the open possibilities like live measurements.
TEST_F(MeasurementRepositoryTest, ImportIsIdempotentPerSourceAndId) {
    const std::vector<ImportedMeasurement> batch = {
        {"a", 1, at(10), true}, {"b", 1, at(20), true}, {"b", 1, at(20), true},  // twice in one call
        {"c", 42, at(30), true}};                                                // unknown door
    {
        MeasurementRepository repo(pool());
        auto stored = repo.import_history("log-1", batch, at(100));
        ASSERT_TRUE(stored.ok()) << stored.status();
        ASSERT_EQ(stored->size(), 2u);
        EXPECT_EQ((*stored)[0].source_id, "a");
        EXPECT_EQ((*stored)[1].source_id, "b");
    }
    MeasurementRepository again(pool());  // a new instance: nothing in memory
    auto second = again.import_history("log-1", batch, at(200));
    ASSERT_TRUE(second.ok()) << second.status();
    EXPECT_TRUE(second->empty());
    // The same ids under another source are other readings.
    auto other = again.import_history("log-2", std::span(batch.data(), 1), at(200));
    ASSERT_TRUE(other.ok());
    EXPECT_EQ(other->size(), 1u);
    EXPECT_EQ(again.list_measurements({1}, 100, "")->measurements.size(), 3u);
    const auto slots = EnvironmentRepository(pool()).list_open_possibilities({1, 1});
    EXPECT_EQ(slots[9].total, 3);  // Monday 09:00-10:00
    EXPECT_EQ(slots[9].opened, 3);
    EXPECT_TRUE(absl::IsInvalidArgument(again.import_history("", batch, at(1)).status()));
}

}  // namespace
}  // namespace roomwise::db::testing
