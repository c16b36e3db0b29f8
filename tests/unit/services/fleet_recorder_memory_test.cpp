// The FleetRecorder's memory once every robot has been heard from does not grow with the
// measurements it stores (docs/benchmarks.md, soak). Its own executable: it replaces the global
// operator new/delete to count the bytes the process holds.
#include <gtest/gtest.h>
#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "allocator/open_possibility_table.hpp"
#include "domain/clock.hpp"
#include "fakes.hpp"
#include "service_fakes.hpp"
#include "services/fleet_recorder.hpp"
#include "services/ports/measurement_store.hpp"

namespace {
std::atomic<long long> g_live_bytes{0};
}  // namespace

void* operator new(std::size_t n) {
    void* p = std::malloc(n == 0 ? 1 : n);
    if (p == nullptr) throw std::bad_alloc();
    g_live_bytes += static_cast<long long>(malloc_usable_size(p));
    return p;
}
// free() on what our operator new took from malloc() is the matching call.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept {
    if (p == nullptr) return;
    g_live_bytes -= static_cast<long long>(malloc_usable_size(p));
    std::free(p);
}
#pragma GCC diagnostic pop
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

namespace roomwise::services {
namespace {

using namespace std::chrono_literals;

/// Stores nothing: the test is about the recorder's memory, not the store's.
class DiscardingMeasurementStore final : public MeasurementStore {
public:
    absl::StatusOr<IngestReport> ingest(std::span<const domain::Measurement> batch,
                                        domain::Timestamp) override {
        return IngestReport{static_cast<long>(batch.size()), 0, static_cast<long>(batch.size())};
    }
    absl::StatusOr<std::vector<ImportedMeasurement>> import_history(
        const std::string&, std::span<const ImportedMeasurement> batch,
        domain::Timestamp) override {
        return std::vector<ImportedMeasurement>(batch.begin(), batch.end());
    }
    absl::StatusOr<MeasurementPage> list_measurements(const MeasurementFilter&, int,
                                                      const std::string&) override {
        return absl::UnimplementedError("listing (fake)");
    }
};

TEST(FleetRecorderMemory, StaysFlatOnceEveryRobotWasHeardFrom) {
    domain::ManualClock clock{allocator::testing::monday_10am()};
    DiscardingMeasurementStore measurements;
    testing::FakeEnvironmentStore env;
    allocator::OpenPossibilityTable table;
    table.set_priors(allocator::testing::test_building());
    FleetRecorder recorder{measurements, env, table, clock};
    const std::vector<std::string> robots{"r1", "r2", "r3", "r4"};
    std::uint64_t next_id = 1;
    const auto one_round = [&] {
        for (const auto& robot : robots) {
            const std::vector<DoorObservation> batch{
                {robot, 1, clock.now() - 1min, (next_id % 2) == 0, next_id}};
            ++next_id;
            ASSERT_TRUE(recorder.ingest(batch).ok());
        }
    };
    one_round();  // every robot heard from once
    const long long after_first = g_live_bytes.load();
    // Twice as many ids per robot as it remembers: the dedup memory is at its bound after this.
    for (std::size_t i = 0; i < 2 * FleetRecorder::kRememberPerRobot; ++i) one_round();
    const long long growth = g_live_bytes.load() - after_first;
    // A node per id (std::set + std::deque) held ~56 bytes x 1024 ids x 4 robots = ~230 KB.
    EXPECT_LT(growth, 4096) << "bytes held after " << next_id - 1 << " measurements";
    EXPECT_EQ(recorder.ingested(), next_id - 1);
    // It still recognises a resend of a recent id (and has forgotten a very old one).
    const std::vector<DoorObservation> resend{{"r1", 1, clock.now() - 1min, true, next_id - 4}};
    auto again = recorder.ingest(resend);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->stored, 0u);
    const std::vector<DoorObservation> ancient{{"r1", 1, clock.now() - 1min, true, 1}};
    auto old = recorder.ingest(ancient);
    ASSERT_TRUE(old.ok());
    EXPECT_EQ(old->stored, 1u);
}

}  // namespace
}  // namespace roomwise::services
