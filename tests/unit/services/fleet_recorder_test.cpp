#include "services/fleet_recorder.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "allocator/open_possibility_table.hpp"
#include "domain/clock.hpp"
#include "fakes.hpp"
#include "service_fakes.hpp"
#include "services/ports/measurement_store.hpp"

namespace roomwise::services {
namespace {

using namespace std::chrono_literals;
using allocator::testing::monday_10am;
using testing::FakeEnvironmentStore;

/// Records every ingest as one call; can fail, throw, or hold the first call until released.
class FakeMeasurementStore final : public MeasurementStore {
public:
    absl::StatusOr<IngestReport> ingest(std::span<const domain::Measurement> batch,
                                        domain::Timestamp received_at) override {
        std::unique_lock lock(mu);
        calls.emplace_back(batch.begin(), batch.end());
        received.push_back(received_at);
        if (hold_first && calls.size() == 1) {
            in_first = true;
            cv.notify_all();
            cv.wait(lock, [&] { return !hold_first; });
        }
        if (throw_next) {
            throw_next = false;
            throw std::runtime_error("connection lost (fake)");
        }
        if (!fail_next.ok()) return std::exchange(fail_next, absl::OkStatus());
        return IngestReport{static_cast<long>(batch.size()), 0, static_cast<long>(batch.size())};
    }
    /// Keeps (source, id) once, as the unique index of migration 0006 does.
    absl::StatusOr<std::vector<ImportedMeasurement>> import_history(
        const std::string& source, std::span<const ImportedMeasurement> batch,
        domain::Timestamp) override {
        std::lock_guard lock(mu);
        std::vector<ImportedMeasurement> out;
        for (const auto& m : batch) {
            if (imported.insert({source, m.source_id}).second) out.push_back(m);
        }
        return out;
    }
    absl::StatusOr<MeasurementPage> list_measurements(const MeasurementFilter&, int,
                                                      const std::string&) override {
        return absl::UnimplementedError("listing (fake)");
    }
    void release() {
        std::lock_guard lock(mu);
        hold_first = false;
        cv.notify_all();
    }
    void await_first() {
        std::unique_lock lock(mu);
        cv.wait(lock, [&] { return in_first; });
    }
    std::size_t call_count() {
        std::lock_guard lock(mu);
        return calls.size();
    }

    std::mutex mu;
    std::condition_variable cv;
    std::vector<std::vector<domain::Measurement>> calls;
    std::vector<domain::Timestamp> received;
    std::set<std::pair<std::string, std::string>> imported;
    bool hold_first = false;
    bool in_first = false;
    bool throw_next = false;
    absl::Status fail_next;
};

class FleetRecorderTest : public ::testing::Test {
protected:
    FleetRecorderTest() { table.set_priors(allocator::testing::test_building()); }

    DoorObservation seen(domain::DoorId door, std::uint64_t id, bool open = true,
                         const std::string& robot = "r1") {
        return DoorObservation{robot, door, clock.now() - 1min, open, id};
    }

    domain::ManualClock clock{monday_10am()};
    FakeMeasurementStore measurements;
    FakeEnvironmentStore env;
    allocator::OpenPossibilityTable table;
    FleetRecorder recorder{measurements, env, table, clock};
};

TEST_F(FleetRecorderTest, StoresAdmittedMeasurementsAndLearnsFromThem) {
    const double before = table.possibility(1, clock.now() - 1min);
    const std::vector<DoorObservation> batch{seen(1, 1), seen(1, 2), seen(99, 3)};
    auto out = recorder.ingest(batch);
    ASSERT_TRUE(out.ok()) << out.status();
    EXPECT_EQ(out->stored, 2u);
    ASSERT_EQ(out->rejected.size(), 1u);  // door 99 is not in the building
    EXPECT_EQ(out->rejected[0].measurement_id, 3u);
    EXPECT_EQ(out->rejected[0].reason, MeasurementRejection::kUnknownDoor);
    ASSERT_EQ(measurements.calls.size(), 1u);
    EXPECT_EQ(measurements.calls[0].size(), 2u);
    EXPECT_EQ(measurements.received[0], clock.now());
    EXPECT_GT(table.possibility(1, clock.now() - 1min), before);
    EXPECT_EQ(recorder.ingested(), 2u);
    EXPECT_EQ(recorder.rejected(MeasurementRejection::kUnknownDoor), 1u);
}

// Issue 16 item 5: history of any age, but not from the future and only for known doors; a
// reading imported twice is a duplicate; the stored ones teach the table.
TEST_F(FleetRecorderTest, ImportedHistoryIsAdmittedByItsOwnRulesAndStoredOnce) {
    const auto last_year = clock.now() - 24h * 364;  // the same weekday and hour a year ago
    const double before = table.possibility(1, last_year);
    const std::vector<HistoryReading> batch{{"a", 1, last_year, true},
                                            {"b", 1, last_year + 1min, true},
                                            {"c", 99, last_year, true},
                                            {"d", 1, clock.now() + 1h, true}};
    auto out = recorder.import_history("door-log", batch);
    ASSERT_TRUE(out.ok()) << out.status();
    EXPECT_EQ(out->stored, 2u);
    EXPECT_EQ(out->duplicates, 0u);
    ASSERT_EQ(out->rejected.size(), 2u);
    EXPECT_EQ(out->rejected[0].id, "c");
    EXPECT_EQ(out->rejected[0].reason, MeasurementRejection::kUnknownDoor);
    EXPECT_EQ(out->rejected[1].id, "d");
    EXPECT_EQ(out->rejected[1].reason, MeasurementRejection::kInFuture);
    EXPECT_GT(table.possibility(1, last_year), before);
    auto again = recorder.import_history("door-log", batch);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->stored, 0u);
    EXPECT_EQ(again->duplicates, 2u);
    EXPECT_EQ(recorder.ingested(), 2u);
}

// Issue 16 item 5: a fixed door sensor's readings are live measurements (a year-old reading
// is refused as too_old, unlike in an import), stored under "sensor:<name>" once per id, and
// teach the table like a robot's.
TEST_F(FleetRecorderTest, SensorReadingsAreAdmittedAsLiveAndStoredOncePerSensorAndId) {
    const auto now = clock.now();
    const double before = table.possibility(2, now - 1min);
    const std::vector<HistoryReading> batch{{"2@1", 2, now - 1min, true},
                                            {"2@2", 2, now - 30s, true},
                                            {"2@3", 2, now - 24h * 364, true},
                                            {"2@4", 2, now + 1h, false},
                                            {"9@1", 99, now - 1min, true}};
    auto out = recorder.report_sensor_readings("contacts-east", batch);
    ASSERT_TRUE(out.ok()) << out.status();
    EXPECT_EQ(out->stored, 2u);
    ASSERT_EQ(out->rejected.size(), 3u);
    EXPECT_EQ(out->rejected[0].id, "2@3");
    EXPECT_EQ(out->rejected[0].reason, MeasurementRejection::kTooOld);
    EXPECT_EQ(out->rejected[1].reason, MeasurementRejection::kInFuture);
    EXPECT_EQ(out->rejected[2].reason, MeasurementRejection::kUnknownDoor);
    EXPECT_TRUE(measurements.imported.contains({"sensor:contacts-east", "2@1"}));
    EXPECT_GT(table.possibility(2, now - 1min), before);
    EXPECT_EQ(recorder.rejected(MeasurementRejection::kTooOld), 1u);

    // A retry after a lost response stores nothing twice; another sensor's ids are its own.
    auto retry = recorder.report_sensor_readings("contacts-east", std::span(batch).first(2));
    ASSERT_TRUE(retry.ok());
    EXPECT_EQ(retry->stored, 0u);
    EXPECT_EQ(retry->duplicates, 2u);
    auto other = recorder.report_sensor_readings("contacts-west", std::span(batch).first(1));
    ASSERT_TRUE(other.ok());
    EXPECT_EQ(other->stored, 1u);
}

TEST_F(FleetRecorderTest, AResentMeasurementIsStoredOnce) {
    const std::vector<DoorObservation> batch{seen(1, 7)};
    ASSERT_TRUE(recorder.ingest(batch).ok());
    auto again = recorder.ingest(batch);  // the ack was lost, the robot resends
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->stored, 0u);
    EXPECT_EQ(measurements.calls.size(), 1u);
    // The same id from another robot is another measurement.
    ASSERT_TRUE(recorder.ingest(std::vector<DoorObservation>{seen(1, 7, true, "r2")}).ok());
    EXPECT_EQ(measurements.calls.size(), 2u);
}

TEST_F(FleetRecorderTest, AFailedWriteIsReportedAndNotRemembered) {
    const std::vector<DoorObservation> batch{seen(2, 5)};
    measurements.fail_next = absl::InvalidArgumentError("rejected (fake)");
    EXPECT_TRUE(absl::IsInvalidArgument(recorder.ingest(batch).status()));
    measurements.throw_next = true;
    EXPECT_THROW((void)recorder.ingest(batch), std::runtime_error);
    EXPECT_EQ(recorder.ingested(), 0u);
    auto retry = recorder.ingest(batch);  // nothing was stored, so the resend is
    ASSERT_TRUE(retry.ok()) << retry.status();
    EXPECT_EQ(retry->stored, 1u);
    EXPECT_EQ(measurements.calls.size(), 3u);
}

TEST_F(FleetRecorderTest, ConcurrentIngestsAreGroupCommitted) {
    measurements.hold_first = true;
    std::thread first([&] { EXPECT_TRUE(recorder.ingest(std::vector{seen(1, 1)}).ok()); });
    measurements.await_first();  // its transaction is running
    std::vector<std::thread> queued;
    for (std::uint64_t i = 2; i <= 4; ++i) {
        queued.emplace_back([&, i] { EXPECT_TRUE(recorder.ingest(std::vector{seen(2, i)}).ok()); });
    }
    // Let the three reach the queue (they cannot be stored while the first holds the store).
    std::this_thread::sleep_for(300ms);
    EXPECT_EQ(measurements.call_count(), 1u);
    measurements.release();
    first.join();
    for (auto& t : queued) t.join();
    ASSERT_EQ(measurements.calls.size(), 2u) << "the three waiting calls share one write";
    EXPECT_EQ(measurements.calls[1].size(), 3u);
    EXPECT_EQ(recorder.ingested(), 4u);
}

TEST_F(FleetRecorderTest, HeartbeatsAreOneWriteAndADisconnectWins) {
    recorder.robot_heartbeat("r1", 50.0, {});
    recorder.robot_heartbeat("r1", 49.0, {});
    recorder.robot_heartbeat("r2", 80.0, {});
    ASSERT_TRUE(recorder.flush_heartbeats().ok());
    ASSERT_EQ(env.heartbeat_writes.size(), 1u);
    ASSERT_EQ(env.heartbeat_writes[0].size(), 2u);
    EXPECT_DOUBLE_EQ(env.heartbeat_writes[0][0].battery_pct, 49.0);  // the latest per robot

    recorder.robot_heartbeat("r1", 48.0, {});
    ASSERT_TRUE(recorder.robot_seen("r1", 47.0, {}, /*connected=*/false, std::nullopt).ok());
    ASSERT_EQ(env.upserts.size(), 1u);
    EXPECT_FALSE(env.upserts[0].connected);
    ASSERT_TRUE(recorder.flush_heartbeats().ok());
    EXPECT_TRUE(env.heartbeat_writes.back().empty());  // the earlier heartbeat was dropped
}

TEST_F(FleetRecorderTest, AFactsheetIsStoredAsReceivedNow) {
    domain::RobotFactsheet f;
    f.manufacturer = "acme";
    f.received_at = domain::Timestamp{};  // what the robot says is not when the server got it
    clock.advance(5s);
    ASSERT_TRUE(recorder.robot_factsheet("r1", f).ok());
    ASSERT_EQ(env.factsheets.size(), 1u);
    EXPECT_EQ(env.factsheets[0].first, "r1");
    EXPECT_EQ(env.factsheets[0].second.manufacturer, "acme");
    EXPECT_EQ(env.factsheets[0].second.received_at, clock.now());
}

}  // namespace
}  // namespace roomwise::services
