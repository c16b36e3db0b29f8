#include "db/migrator.hpp"

#include <fstream>

#include "pg_fixture.hpp"

namespace roomwise::db::testing {
namespace {

TEST(MigratorTest, AppliedOnceSecondRunAppliesNothing) {
    auto& pool = PgEnvironment::get().pool();
    Migrator migrator(pool, kDefaultMigrationsDir);
    auto files = migrator.list();
    ASSERT_TRUE(files.ok()) << files.status();
    ASSERT_FALSE(files->empty());
    EXPECT_EQ(files->front().version, 1);
    EXPECT_EQ(files->front().name, "init");
    // The environment already applied everything.
    auto again = migrator.apply();
    ASSERT_TRUE(again.ok()) << again.status();
    EXPECT_TRUE(again->empty());
    EXPECT_EQ(migrator.applied_versions().size(), files->size());
}

TEST(MigratorTest, NewFileIsAppliedAndBrokenFileRollsBack) {
    const auto dir = PgEnvironment::get().scratch_dir("migrations");
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(std::filesystem::path(kDefaultMigrationsDir) / "0001_init.sql",
                               dir / "0001_init.sql");
    std::ofstream(dir / "0900_test_table.sql") << "CREATE TABLE migrator_probe (x int);\n"
                                                  "INSERT INTO migrator_probe VALUES (1);\n";
    std::ofstream(dir / "0901_broken.sql") << "CREATE TABLE migrator_broken (x int);\n"
                                              "SELECT no_such_function();\n";
    auto& pool = PgEnvironment::get().pool();
    Migrator migrator(pool, dir);
    auto applied = migrator.apply();
    ASSERT_FALSE(applied.ok());
    EXPECT_NE(applied.status().message().find("0901_broken.sql"), std::string::npos);
    auto conn = pool.acquire();
    constexpr Statement kProbe{"probe",
                               "SELECT to_regclass('migrator_probe') IS NOT NULL,"
                               " to_regclass('migrator_broken') IS NOT NULL"};
    auto r = conn->exec(kProbe);
    EXPECT_TRUE(r[0].get<bool>(0));
    EXPECT_FALSE(r[0].get<bool>(1));  // rolled back with its file
    // Leave the shared database as the other tests expect it.
    constexpr Statement kDrop{"drop_probe", "DROP TABLE migrator_probe"};
    constexpr Statement kForget{"forget", "DELETE FROM schema_migrations WHERE version = 900"};
    conn->exec(kDrop);
    conn->exec(kForget);
}

TEST(MigratorTest, BadFileNameIsRejected) {
    const auto dir = PgEnvironment::get().scratch_dir("badnames");
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "init.sql") << "SELECT 1;";
    auto files = Migrator(PgEnvironment::get().pool(), dir).list();
    ASSERT_FALSE(files.ok());
    EXPECT_TRUE(absl::IsInvalidArgument(files.status()));
}

}  // namespace
}  // namespace roomwise::db::testing
