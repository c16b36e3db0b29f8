// Measurement ingest into PostgreSQL, open-possibility slot and door updates included:
// MeasurementRepository::ingest in batches vs ingest_one (one row, one commit), same run,
// same embedded cluster. Usage: roomwise_bench_ingest [building.yaml]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "db/building_repository.hpp"
#include "db/connection_pool.hpp"
#include "db/embedded_postgres.hpp"
#include "db/measurement_repository.hpp"
#include "db/migrator.hpp"
#include "domain/measurement.hpp"
#include "world/world.hpp"

namespace {

using namespace roomwise;
using Steady = std::chrono::steady_clock;

constexpr int kBatchTotal = 200'000;
constexpr int kBatchSize = 500;
constexpr int kNaiveTotal = 3'000;
constexpr double kRateTarget = 20'000.0;
constexpr double kRatioTarget = 20.0;

double s_since(Steady::time_point t0) {
    return std::chrono::duration<double>(Steady::now() - t0).count();
}

/// `n` measurements over every door of the building, timestamps spread evenly over one week
/// starting at `start` (so every weekday x hour slot is hit), ~60 % open, 8 robots.
std::vector<domain::Measurement> make_measurements(int n, const domain::Building& b,
                                                   domain::Timestamp start, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::size_t> door(0, b.doors.size() - 1);
    std::bernoulli_distribution open(0.6);
    const auto week = std::chrono::duration_cast<domain::Duration>(std::chrono::days(7));
    std::vector<domain::Measurement> out(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        auto& m = out[static_cast<std::size_t>(i)];
        m.door_id = b.doors[door(rng)].id;
        m.robot_id = "bench-robot-" + std::to_string(i % 8);
        m.measured_at = start + week / n * i;
        m.open = open(rng);
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    const char* path = argc > 1 ? argv[1] : ROOMWISE_OFFICE_BUILDING;
    auto world = world::load_world(path);
    if (!world.ok()) {
        std::fprintf(stderr, "%s\n", std::string(world.status().message()).c_str());
        return 1;
    }
    const auto root = std::filesystem::temp_directory_path() /
                      ("roomwise-bench-ingest-" + std::to_string(getpid()));
    int rc = 0;
    {
        db::EmbeddedPostgresConfig pgc;
        pgc.data_dir = root / "pgdata";
        pgc.durable = false;
        auto pg = db::EmbeddedPostgres::start(pgc);
        if (!pg.ok()) {
            std::fprintf(stderr, "postgres: %s\n", std::string(pg.status().message()).c_str());
            return 1;
        }
        db::ConnectionPool pool({(*pg)->connection_url(), 2});
        db::Migrator migrator(pool, db::kDefaultMigrationsDir);
        db::BuildingRepository buildings(pool);
        if (!migrator.apply().ok() || !buildings.load_building(world->building).ok()) {
            std::fprintf(stderr, "setup failed\n");
            return 1;
        }
        db::MeasurementRepository repo(pool);
        using namespace std::chrono;
        // 2026-01-05 is a Monday.
        const domain::Timestamp start = sys_days{year{2026} / January / 5};
        const auto received = start + days(8);
        const auto batch_data = make_measurements(kBatchTotal, world->building, start, 1);
        const auto naive_data = make_measurements(kNaiveTotal, world->building, start, 2);

        db::IngestReport batched;
        const auto t0 = Steady::now();
        for (std::size_t i = 0; i < batch_data.size(); i += kBatchSize) {
            const std::span<const domain::Measurement> batch(
                batch_data.data() + i, std::min<std::size_t>(kBatchSize, batch_data.size() - i));
            auto r = repo.ingest(batch, received);
            if (!r.ok()) {
                std::fprintf(stderr, "ingest: %s\n", std::string(r.status().message()).c_str());
                return 1;
            }
            batched.stored += r->stored;
            batched.unknown_door += r->unknown_door;
            batched.slots_updated += r->slots_updated;
        }
        const double batch_s = s_since(t0);

        db::IngestReport naive;
        const auto t1 = Steady::now();
        for (const auto& m : naive_data) {
            auto r = repo.ingest_one(m, received);
            if (!r.ok()) {
                std::fprintf(stderr, "ingest_one: %s\n", std::string(r.status().message()).c_str());
                return 1;
            }
            naive.stored += r->stored;
            naive.slots_updated += r->slots_updated;
        }
        const double naive_s = s_since(t1);

        const double batch_rate = static_cast<double>(batched.stored) / batch_s;
        const double naive_rate = static_cast<double>(naive.stored) / naive_s;
        const double ratio = batch_rate / naive_rate;
        std::printf(
            "Ingest benchmark: %s, %zu doors, one week of timestamps (168 hourly slots "
            "per door)\nembedded PostgreSQL 15 (fsync off, durable=false)\n\n",
            path, world->building.doors.size());
        std::printf("%-40s %9s %9s %10s %12s %12s %6s\n", "row", "rows", "seconds", "rows/s",
                    "slot upd.", "target", "");
        char row[64];
        std::snprintf(row, sizeof row, "ingest, batches of %d", kBatchSize);
        std::printf("%-40s %9ld %9.2f %10.0f %12ld %12s %6s\n", row, batched.stored, batch_s,
                    batch_rate, batched.slots_updated, ">= 20000/s",
                    batch_rate >= kRateTarget ? "PASS" : "MISS");
        std::printf("%-40s %9ld %9.2f %10.0f %12ld %12s %6s\n", "ingest_one (one row, one commit)",
                    naive.stored, naive_s, naive_rate, naive.slots_updated, "-", "");
        std::printf("%-40s %9s %9s %9.1fx %12s %12s %6s\n", "ratio batched / one-by-one", "", "",
                    ratio, "", ">= 20x", ratio >= kRatioTarget ? "PASS" : "MISS");
        if (batched.unknown_door > 0) rc = 1;
        (void)(*pg)->stop();
    }
    std::error_code ec;
    std::filesystem::remove_all(root, ec);
    return rc;
}
