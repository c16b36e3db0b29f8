// Measurement ingest into PostgreSQL, open-possibility slot and door updates included:
// MeasurementRepository::ingest in batches vs ingest_one (one row, one commit), same run.
// Twice: on a cluster with fsync off (durable=false, as the tests run) and on one with fsync on
// (durable=true, a user's database), printed side by side with the ratio fsync on / off.
// Usage: roomwise_bench_ingest [building.yaml]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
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

/// One cluster's figures.
struct Figures {
    db::IngestReport batched;
    db::IngestReport naive;
    double batch_s = 0;
    double naive_s = 0;
    [[nodiscard]] double batch_rate() const { return static_cast<double>(batched.stored) / batch_s; }
    [[nodiscard]] double naive_rate() const { return static_cast<double>(naive.stored) / naive_s; }
};

/// Starts a fresh embedded cluster (fsync on when `durable`) in `dir`, loads the building and
/// times both ingest paths; nullopt (after a message) when something failed.
std::optional<Figures> run(const std::filesystem::path& dir, bool durable,
                           const domain::Building& building) {
    db::EmbeddedPostgresConfig pgc;
    pgc.data_dir = dir / "pgdata";
    pgc.durable = durable;
    auto pg = db::EmbeddedPostgres::start(pgc);
    if (!pg.ok()) {
        std::fprintf(stderr, "postgres: %s\n", std::string(pg.status().message()).c_str());
        return std::nullopt;
    }
    Figures f;
    {
        db::ConnectionPool pool({(*pg)->connection_url(), 2});
        db::Migrator migrator(pool, db::kDefaultMigrationsDir);
        db::BuildingRepository buildings(pool);
        if (!migrator.apply().ok() || !buildings.load_building(building).ok()) {
            std::fprintf(stderr, "setup failed\n");
            return std::nullopt;
        }
        db::MeasurementRepository repo(pool);
        using namespace std::chrono;
        // 2026-01-05 is a Monday.
        const domain::Timestamp start = sys_days{year{2026} / January / 5};
        const auto received = start + days(8);
        const auto batch_data = make_measurements(kBatchTotal, building, start, 1);
        const auto naive_data = make_measurements(kNaiveTotal, building, start, 2);

        const auto t0 = Steady::now();
        for (std::size_t i = 0; i < batch_data.size(); i += kBatchSize) {
            const std::span<const domain::Measurement> batch(
                batch_data.data() + i, std::min<std::size_t>(kBatchSize, batch_data.size() - i));
            auto r = repo.ingest(batch, received);
            if (!r.ok()) {
                std::fprintf(stderr, "ingest: %s\n", std::string(r.status().message()).c_str());
                return std::nullopt;
            }
            f.batched.stored += r->stored;
            f.batched.unknown_door += r->unknown_door;
            f.batched.slots_updated += r->slots_updated;
        }
        f.batch_s = s_since(t0);

        const auto t1 = Steady::now();
        for (const auto& m : naive_data) {
            auto r = repo.ingest_one(m, received);
            if (!r.ok()) {
                std::fprintf(stderr, "ingest_one: %s\n", std::string(r.status().message()).c_str());
                return std::nullopt;
            }
            f.naive.stored += r->stored;
            f.naive.slots_updated += r->slots_updated;
        }
        f.naive_s = s_since(t1);
    }
    (void)(*pg)->stop();
    return f;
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
    const auto off = run(root / "fsync-off", false, world->building);
    const auto on = off ? run(root / "fsync-on", true, world->building) : std::nullopt;
    std::error_code ec;
    std::filesystem::remove_all(root, ec);
    if (!off || !on) return 1;

    std::printf(
        "Ingest benchmark: %s, %zu doors, one week of timestamps (168 hourly slots per door)\n"
        "embedded PostgreSQL 15, two fresh clusters in one run: fsync off (durable=false: "
        "fsync, synchronous_commit, full_page_writes off, as the tests run) and fsync on "
        "(durable=true, PostgreSQL's defaults, as a user's database runs)\n\n",
        path, world->building.doors.size());
    std::printf("%-36s %5s %8s %8s %10s %10s %12s %6s %9s\n", "row", "fsync", "rows", "seconds",
                "rows/s", "slot upd.", "target", "", "on / off");
    char batched_row[64];
    std::snprintf(batched_row, sizeof batched_row, "ingest, batches of %d", kBatchSize);
    for (const auto* f : {&*off, &*on}) {
        const bool durable = f == &*on;
        const double ratio = on->batch_rate() / off->batch_rate();
        std::printf("%-36s %5s %8ld %8.2f %10.0f %10ld %12s %6s %9s\n", batched_row,
                    durable ? "on" : "off", f->batched.stored, f->batch_s, f->batch_rate(),
                    f->batched.slots_updated, ">= 20000/s",
                    f->batch_rate() >= kRateTarget ? "PASS" : "MISS",
                    durable ? (std::to_string(ratio).substr(0, 5) + "x").c_str() : "");
    }
    for (const auto* f : {&*off, &*on}) {
        const bool durable = f == &*on;
        const double ratio = on->naive_rate() / off->naive_rate();
        std::printf("%-36s %5s %8ld %8.2f %10.0f %10ld %12s %6s %9s\n",
                    "ingest_one (one row, one commit)", durable ? "on" : "off", f->naive.stored,
                    f->naive_s, f->naive_rate(), f->naive.slots_updated, "-", "",
                    durable ? (std::to_string(ratio).substr(0, 5) + "x").c_str() : "");
    }
    for (const auto* f : {&*off, &*on}) {
        const double ratio = f->batch_rate() / f->naive_rate();
        std::printf("%-36s %5s %8s %8s %9.1fx %10s %12s %6s\n", "ratio batched / one-by-one",
                    f == &*on ? "on" : "off", "", "", ratio, "", ">= 20x",
                    ratio >= kRatioTarget ? "PASS" : "MISS");
    }
    return off->batched.unknown_door > 0 || on->batched.unknown_door > 0 ? 1 : 0;
}
