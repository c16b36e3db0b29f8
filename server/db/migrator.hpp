#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "db/connection_pool.hpp"

#ifndef ROOMWISE_MIGRATIONS_DIR
#define ROOMWISE_MIGRATIONS_DIR "migrations"
#endif

namespace roomwise::db {

/// The migrations directory of the source tree (a compile definition), the default for tests
/// and for a binary run from the build tree.
inline constexpr const char* kDefaultMigrationsDir = ROOMWISE_MIGRATIONS_DIR;

/// One migration file, `NNNN_name.sql`.
struct Migration {
    int version = 0;
    std::string name;
    std::filesystem::path path;
};

/// Applies forward-only SQL migrations in version order, each in its own transaction, and
/// records them in `schema_migrations(version, name, applied_at)`. Every transaction first takes
/// `pg_advisory_xact_lock`, so servers starting together apply each file exactly once.
class Migrator {
public:
    Migrator(ConnectionPool& pool, std::filesystem::path migrations_dir);

    /// Files in the directory, sorted; INVALID_ARGUMENT for a badly named .sql file or a
    /// duplicate version, NOT_FOUND if the directory is missing.
    [[nodiscard]] absl::StatusOr<std::vector<Migration>> list() const;

    /// Applies the missing migrations; returns those applied now (empty when up to date).
    /// A failing file rolls back alone and stops the run (INVALID_ARGUMENT with its name).
    [[nodiscard]] absl::StatusOr<std::vector<Migration>> apply();

    /// Versions recorded as applied.
    [[nodiscard]] std::vector<int> applied_versions();

private:
    ConnectionPool& pool_;
    std::filesystem::path dir_;
};

}  // namespace roomwise::db
