#include "db/embedded_postgres.hpp"

#include <signal.h>

#include <fstream>
#include <thread>

#include "db/building_repository.hpp"
#include "db/errors.hpp"
#include "db/migrator.hpp"
#include "pg_fixture.hpp"

namespace roomwise::db::testing {
namespace {

inline constexpr Statement kCountRooms{"count_rooms", "SELECT count(*) FROM rooms"};

TEST(EmbeddedPostgresTest, MissingBinariesSayWhatToInstall) {
    auto dir = find_postgres_bin_dir(std::filesystem::path("/nonexistent/bin"));
    ASSERT_FALSE(dir.ok());
    EXPECT_TRUE(absl::IsNotFound(dir.status()));
    EXPECT_NE(dir.status().message().find("apt-get install postgresql-15"), std::string::npos);
    EXPECT_TRUE(find_postgres_bin_dir().ok());
}

TEST(EmbeddedPostgresTest, PortDerivedFromDataDirAndUrlPointsAtSocket) {
    auto& pg = PgEnvironment::get().postgres();
    EXPECT_GE(pg.port(), 20000);
    EXPECT_LT(pg.port(), 40000);
    EXPECT_NE(pg.connection_url().find("host=" + pg.socket_dir().string()), std::string::npos);
    EXPECT_TRUE(
        std::filesystem::exists(pg.socket_dir() / (".s.PGSQL." + std::to_string(pg.port()))));
}

// Restart keeps data, a killed postmaster (stale postmaster.pid) is recovered from, and a pool
// reconnects after the server comes back.
TEST(EmbeddedPostgresTest, RestartKeepsDataAndSurvivesCrash) {
    EmbeddedPostgresConfig config;
    config.data_dir = PgEnvironment::get().scratch_dir("restart") / "pgdata";
    config.durable = false;
    std::string url;
    {
        auto pg = EmbeddedPostgres::start(config);
        ASSERT_TRUE(pg.ok()) << pg.status();
        url = (*pg)->connection_url();
        ConnectionPool pool({url, 2});
        ASSERT_TRUE(Migrator(pool, kDefaultMigrationsDir).apply().ok());
        ASSERT_TRUE(BuildingRepository(pool).load_building(small_building()).ok());
        ASSERT_TRUE((*pg)->stop().ok());
        // The server is gone: infrastructure failure, not a value.
        EXPECT_THROW((void)pool.acquire()->exec(kCountRooms), DatabaseUnavailable);
    }
    {
        auto pg = EmbeddedPostgres::start(config);
        ASSERT_TRUE(pg.ok()) << pg.status();
        EXPECT_EQ((*pg)->connection_url(), url);
        ConnectionPool pool({url, 2});
        EXPECT_EQ(pool.acquire()->exec(kCountRooms)[0].get<std::int64_t>(0), 2);
        EXPECT_TRUE(Migrator(pool, kDefaultMigrationsDir).apply()->empty());

        // Crash: SIGKILL the postmaster, leaving postmaster.pid behind.
        std::ifstream pidfile(config.data_dir / "postmaster.pid");
        pid_t pid = 0;
        pidfile >> pid;
        ASSERT_GT(pid, 0);
        ASSERT_EQ(kill(pid, SIGKILL), 0);
        for (int i = 0; i < 100 && kill(pid, 0) == 0; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        EXPECT_THROW((void)pool.acquire()->exec(kCountRooms), DatabaseUnavailable);
        (*pg).reset();  // its stop() fails quietly: nothing runs
        auto again = EmbeddedPostgres::start(config);
        ASSERT_TRUE(again.ok()) << again.status();
        // The same pool reconnects its broken connection.
        EXPECT_EQ(pool.acquire()->exec(kCountRooms)[0].get<std::int64_t>(0), 2);
    }
}

}  // namespace
}  // namespace roomwise::db::testing
