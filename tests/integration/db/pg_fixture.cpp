#include "pg_fixture.hpp"

#include <unistd.h>

#include <random>

#include "db/migrator.hpp"

namespace roomwise::db::testing {
namespace {

PgEnvironment* g_env = nullptr;

inline constexpr Statement kTruncateAll{
    "truncate_all",
    "TRUNCATE rooms, doors, positions, custom_points, robots, charging_stations, tasks,"
    " measurements, open_possibilities, exe_weights, door_weights, charging_station_weights,"
    " thresholds, exe_rs RESTART IDENTITY CASCADE"};

}  // namespace

void PgEnvironment::SetUp() {
    std::random_device rd;
    root_ = std::filesystem::temp_directory_path() /
            ("roomwise-db-test-" + std::to_string(getpid()) + "-" + std::to_string(rd() % 100000));
    EmbeddedPostgresConfig config;
    config.data_dir = root_ / "pgdata";
    config.durable = false;
    auto pg = EmbeddedPostgres::start(config);
    ASSERT_TRUE(pg.ok()) << pg.status();
    pg_ = *std::move(pg);
    pool_ = std::make_unique<ConnectionPool>(ConnectionPoolConfig{pg_->connection_url(), 10});
    Migrator migrator(*pool_, kDefaultMigrationsDir);
    auto applied = migrator.apply();
    ASSERT_TRUE(applied.ok()) << applied.status();
}

void PgEnvironment::TearDown() {
    pool_.reset();
    if (pg_) {
        EXPECT_TRUE(pg_->stop().ok());
    }
    pg_.reset();
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
}

PgEnvironment& PgEnvironment::get() { return *g_env; }

void PgTest::SetUp() {
    auto conn = pool().acquire();
    conn->exec(kTruncateAll);
}

domain::Building small_building() {
    domain::Building b;
    b.name = "test";
    b.rooms = {{1, "office", "office", 0, 5, 0, 5}, {2, "meeting", "meeting", 10, 15, 0, 5}};
    b.doors = {{1, "office door", {2.5, 5.5}, 1, 0.8}, {2, "meeting door", {12.5, 5.5}, 2, 0.3}};
    b.stations = {{1, "station 1", {7.5, 8.0}}};
    return b;
}

domain::Timestamp at(double s) {
    using namespace std::chrono;
    return time_point_cast<domain::Duration>(sys_days{year{2020} / June / 1} + hours{9} +
                                             duration_cast<microseconds>(duration<double>(s)));
}

}  // namespace roomwise::db::testing

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    roomwise::db::testing::g_env = new roomwise::db::testing::PgEnvironment;
    ::testing::AddGlobalTestEnvironment(roomwise::db::testing::g_env);  // gtest owns it
    return RUN_ALL_TESTS();
}
