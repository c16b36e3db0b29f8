// FleetRecorder against the embedded cluster: concurrent ingests are group-committed yet every
// measurement is stored exactly once and counted; heartbeats are written in one batch and never
// overwrite a disconnect noted after them.
#include "services/fleet_recorder.hpp"

#include <atomic>
#include <thread>
#include <vector>

#include "allocator/open_possibility_table.hpp"
#include "db/building_repository.hpp"
#include "db/environment_repository.hpp"
#include "db/measurement_repository.hpp"
#include "domain/clock.hpp"
#include "pg_fixture.hpp"

namespace roomwise::db::testing {
namespace {

class FleetRecorderTest : public PgTest {
protected:
    void SetUp() override {
        PgTest::SetUp();
        ASSERT_TRUE(BuildingRepository(pool()).load_building(small_building()).ok());
        table_.set_priors(small_building());
    }
    MeasurementRepository measurements_{pool()};
    EnvironmentRepository env_{pool()};
    allocator::OpenPossibilityTable table_;
    domain::ManualClock clock_{at(0)};
    services::FleetRecorder recorder_{measurements_, env_, table_, clock_};
};

TEST_F(FleetRecorderTest, ConcurrentIngestsAreEachStoredOnce) {
    constexpr int kRobots = 16;
    constexpr int kPerRobot = 20;
    std::vector<std::thread> robots;
    std::atomic<int> failures{0};
    for (int r = 0; r < kRobots; ++r) {
        robots.emplace_back([&, r] {
            for (int i = 0; i < kPerRobot; ++i) {
                // Each message once, and every fifth sent again (a resend after a lost ack).
                for (int copy = 0; copy < (i % 5 == 0 ? 2 : 1); ++copy) {
                    services::DoorObservation o{"robot-" + std::to_string(r), 1 + (i % 2),
                                                at(i), i % 3 == 0,
                                                static_cast<std::uint64_t>(i + 1)};
                    auto n = recorder_.ingest(std::span(&o, 1));
                    if (!n.ok()) ++failures;
                }
            }
        });
    }
    for (auto& t : robots) t.join();
    EXPECT_EQ(failures.load(), 0);
    EXPECT_EQ(recorder_.ingested(), static_cast<std::uint64_t>(kRobots * kPerRobot));
    MeasurementFilter all;
    std::size_t stored = 0;
    std::string token;
    do {
        auto page = measurements_.list_measurements(all, 100, token);
        ASSERT_TRUE(page.ok()) << page.status();
        stored += page->measurements.size();
        token = page->next_page_token;
    } while (!token.empty());
    EXPECT_EQ(stored, static_cast<std::size_t>(kRobots * kPerRobot));
}

TEST_F(FleetRecorderTest, AFutureDatedMeasurementIsRefusedAndTheRestOfItsBatchStored) {
    std::vector<domain::Measurement> seen;
    services::FleetRecorder::Options options;
    options.on_stored = [&](std::span<const domain::Measurement> stored) {
        seen.insert(seen.end(), stored.begin(), stored.end());
    };
    services::FleetRecorder recorder{measurements_, env_, table_, clock_, options};
    std::vector<services::DoorObservation> batch{
        {"robot-1", 1, at(-60), true, 1},
        {"robot-1", 2, at(301), true, 2},
        {"robot-1", 1, domain::Timestamp{} + std::chrono::hours(1), true, 3}};  // unset clock
    auto outcome = recorder.ingest(batch);
    ASSERT_TRUE(outcome.ok()) << outcome.status();
    EXPECT_EQ(outcome->stored, 1u);
    ASSERT_EQ(outcome->rejected.size(), 2u);
    EXPECT_EQ(outcome->rejected[0].measurement_id, 2u);
    EXPECT_EQ(outcome->rejected[0].reason, services::MeasurementRejection::kInFuture);
    EXPECT_EQ(outcome->rejected[1].measurement_id, 3u);
    EXPECT_EQ(outcome->rejected[1].reason, services::MeasurementRejection::kTooOld);
    EXPECT_EQ(recorder.rejected(services::MeasurementRejection::kInFuture), 1u);
    EXPECT_EQ(recorder.rejected(services::MeasurementRejection::kTooOld), 1u);
    auto page = measurements_.list_measurements({}, 100, "");
    ASSERT_TRUE(page.ok()) << page.status();
    ASSERT_EQ(page->measurements.size(), 1u);
    EXPECT_EQ(page->measurements[0].door_id, 1);
    ASSERT_EQ(seen.size(), 1u);  // handed on once stored
    EXPECT_EQ(seen[0].door_id, 1);
}

TEST_F(FleetRecorderTest, HeartbeatsAreBatchedAndADisconnectWins) {
    ASSERT_TRUE(recorder_.robot_seen("a", 90.0, {1, 1, 0}, true, std::nullopt).ok());
    ASSERT_TRUE(recorder_.robot_seen("b", 80.0, {2, 2, 0}, true, std::nullopt).ok());
    recorder_.robot_heartbeat("a", 70.0, {3, 4, 0.5});
    recorder_.robot_heartbeat("b", 60.0, {5, 6, 0.5});
    // b disconnects after its heartbeat was noted: the flush must not mark it connected again.
    ASSERT_TRUE(recorder_.robot_seen("b", 60.0, {5, 6, 0.5}, false, std::nullopt).ok());
    clock_.advance(std::chrono::seconds(5));
    ASSERT_TRUE(recorder_.flush_heartbeats().ok());
    const auto robots = env_.list_robots();
    ASSERT_EQ(robots.size(), 2u);
    for (const auto& r : robots) {
        if (r.id == "a") {
            EXPECT_TRUE(r.connected);
            EXPECT_EQ(r.battery_pct, 70.0);
            ASSERT_TRUE(r.pose);
            EXPECT_DOUBLE_EQ(r.pose->x_m, 3.0);
            EXPECT_EQ(r.last_seen, at(5));
        } else {
            EXPECT_FALSE(r.connected);
            EXPECT_EQ(r.battery_pct, 60.0);
        }
    }
}

}  // namespace
}  // namespace roomwise::db::testing
