#include "db/migrator.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

#include "db/errors.hpp"
#include "db/transaction.hpp"

namespace roomwise::db {
namespace fs = std::filesystem;
namespace {

// Arbitrary 64-bit key shared by every Roomwise server ("roomwise" in ASCII).
inline constexpr long long kMigrationLockKey = 0x726f6f6d77697365LL;

inline constexpr Statement kLock{"migration_lock", "SELECT pg_advisory_xact_lock($1)"};
inline constexpr Statement kCreateTable{"create_schema_migrations",
                                        "CREATE TABLE IF NOT EXISTS schema_migrations ("
                                        " version integer PRIMARY KEY,"
                                        " name text NOT NULL,"
                                        " applied_at timestamptz NOT NULL DEFAULT now())"};
inline constexpr Statement kIsApplied{"migration_applied",
                                      "SELECT 1 FROM schema_migrations WHERE version = $1"};
inline constexpr Statement kRecord{"record_migration",
                                   "INSERT INTO schema_migrations (version, name) VALUES ($1, $2)"};
inline constexpr Statement kAppliedVersions{
    "applied_versions", "SELECT version FROM schema_migrations ORDER BY version"};
inline constexpr Statement kTableExists{"schema_migrations_exists",
                                        "SELECT to_regclass('schema_migrations') IS NOT NULL"};

}  // namespace

Migrator::Migrator(ConnectionPool& pool, fs::path migrations_dir)
    : pool_(pool), dir_(std::move(migrations_dir)) {}

absl::StatusOr<std::vector<Migration>> Migrator::list() const {
    std::error_code ec;
    if (!fs::is_directory(dir_, ec)) {
        return absl::NotFoundError("migrations directory not found: " + dir_.string());
    }
    std::vector<Migration> out;
    for (const auto& e : fs::directory_iterator(dir_)) {
        if (e.path().extension() != ".sql") continue;
        const std::string file = e.path().filename().string();
        const auto underscore = file.find('_');
        int version = 0;
        const auto [p, err] = std::from_chars(file.data(), file.data() + underscore, version);
        if (underscore == std::string::npos || err != std::errc{} ||
            p != file.data() + underscore || version <= 0) {
            return absl::InvalidArgumentError("migration file '" + file +
                                              "' is not named NNNN_name.sql");
        }
        out.push_back(
            {version, file.substr(underscore + 1, file.size() - underscore - 5), e.path()});
    }
    std::sort(out.begin(), out.end(),
              [](const Migration& a, const Migration& b) { return a.version < b.version; });
    for (std::size_t i = 1; i < out.size(); ++i) {
        if (out[i].version == out[i - 1].version) {
            return absl::InvalidArgumentError(
                "two migrations with version " + std::to_string(out[i].version) + ": " +
                out[i - 1].path.string() + ", " + out[i].path.string());
        }
    }
    return out;
}

absl::StatusOr<std::vector<Migration>> Migrator::apply() {
    auto files = list();
    if (!files.ok()) return files.status();
    std::vector<Migration> applied;
    auto conn = pool_.acquire();
    {
        Transaction tx(*conn);
        tx.exec(kLock, kMigrationLockKey);
        tx.exec(kCreateTable);
        tx.commit();
    }
    for (const auto& m : *files) {
        Transaction tx(*conn);
        tx.exec(kLock, kMigrationLockKey);
        if (!tx.exec(kIsApplied, m.version).empty()) continue;  // destructor rolls back
        std::ifstream in(m.path);
        std::stringstream sql;
        sql << in.rdbuf();
        try {
            conn->exec_script(m.path.filename().string(), sql.str());
        } catch (const DatabaseError& e) {
            return absl::InvalidArgumentError("migration " + m.path.string() +
                                              " failed: " + e.what());
        }
        tx.exec(kRecord, m.version, m.name);
        tx.commit();
        applied.push_back(m);
    }
    return applied;
}

std::vector<int> Migrator::applied_versions() {
    auto conn = pool_.acquire();
    if (!conn->exec(kTableExists)[0].get<bool>(0)) return {};
    std::vector<int> out;
    for (auto row : conn->exec(kAppliedVersions)) out.push_back(row.get<int>(0));
    return out;
}

}  // namespace roomwise::db
