#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "db/connection_pool.hpp"
#include "db/embedded_postgres.hpp"
#include "domain/building.hpp"
#include "domain/time.hpp"

namespace roomwise::db::testing {

/// One embedded cluster per test executable, in a fresh temporary directory, migrated from
/// migrations/ (registered as a gtest Environment in pg_fixture.cpp).
class PgEnvironment : public ::testing::Environment {
public:
    void SetUp() override;
    void TearDown() override;

    static PgEnvironment& get();
    EmbeddedPostgres& postgres() { return *pg_; }
    ConnectionPool& pool() { return *pool_; }
    /// A fresh directory for tests that need their own cluster.
    std::filesystem::path scratch_dir(const std::string& name) const { return root_ / name; }

private:
    std::filesystem::path root_;
    std::unique_ptr<EmbeddedPostgres> pg_;
    std::unique_ptr<ConnectionPool> pool_;
};

/// Base fixture: empties every table (except schema_migrations) before each test.
class PgTest : public ::testing::Test {
protected:
    void SetUp() override;
    ConnectionPool& pool() { return PgEnvironment::get().pool(); }
};

/// Two rooms with a door each and one charging station.
domain::Building small_building();

/// 2020-06-01 09:00:00 UTC (a Monday) plus `s` seconds.
domain::Timestamp at(double s = 0.0);

}  // namespace roomwise::db::testing
