#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "absl/status/statusor.h"

namespace roomwise::db {

/// Settings of a private PostgreSQL cluster run by the server itself (docs/database.md).
struct EmbeddedPostgresConfig {
    /// The cluster's data directory (PGDATA); created and initdb'ed on first start, reused after.
    std::filesystem::path data_dir = "var/pgdata";
    /// Port number; it only names the Unix socket (no TCP). 0: derived from `data_dir`, so
    /// clusters in different directories never share one.
    int port = 0;
    std::string database = "roomwise";  ///< created if absent
    std::string user = "roomwise";      ///< superuser of the cluster, trust auth on the socket
    /// Directory of initdb/pg_ctl; nullopt: /usr/lib/postgresql/15/bin, else the newest
    /// /usr/lib/postgresql/*/bin.
    std::optional<std::filesystem::path> bin_dir;
    /// false: initdb --no-sync and fsync=off (tests; data may be lost on power failure).
    bool durable = true;
    std::chrono::seconds start_timeout{60};
};

/// Finds Debian's PostgreSQL server binaries; NOT_FOUND says which package to install.
[[nodiscard]] absl::StatusOr<std::filesystem::path> find_postgres_bin_dir(
    const std::optional<std::filesystem::path>& preferred = std::nullopt);

/// A PostgreSQL cluster listening only on a Unix socket, started by `start` and stopped by
/// `stop()` or the destructor (pg_ctl stop -m fast). Running as root, initdb and pg_ctl run as
/// the Debian `postgres` user (PostgreSQL refuses root); every parent of `data_dir` must then be
/// searchable (o+x) by that user. A stale postmaster.pid after a crash is cleared on start.
class EmbeddedPostgres {
public:
    /// Initialises (first time) and starts the cluster, then creates `database` if absent.
    /// If a postmaster already runs on `data_dir`, it is reused (and stopped by this object).
    static absl::StatusOr<std::unique_ptr<EmbeddedPostgres>> start(EmbeddedPostgresConfig config);

    EmbeddedPostgres(const EmbeddedPostgres&) = delete;
    EmbeddedPostgres& operator=(const EmbeddedPostgres&) = delete;
    ~EmbeddedPostgres();

    /// Stops the server (fast shutdown: open transactions roll back). Idempotent.
    absl::Status stop();

    /// libpq URL of `database`, e.g.
    /// "postgresql:///roomwise?host=/tmp/x/pgdata&port=23456&user=roomwise".
    [[nodiscard]] std::string connection_url() const;
    /// Same for another database of the cluster (e.g. "postgres").
    [[nodiscard]] std::string connection_url(const std::string& database) const;

    [[nodiscard]] const std::filesystem::path& data_dir() const { return config_.data_dir; }
    [[nodiscard]] const std::filesystem::path& socket_dir() const { return socket_dir_; }
    [[nodiscard]] int port() const { return port_; }
    [[nodiscard]] bool running() const { return running_; }

private:
    EmbeddedPostgres(EmbeddedPostgresConfig config, std::filesystem::path bin_dir);
    absl::Status init_and_start();
    absl::Status create_database();

    EmbeddedPostgresConfig config_;
    std::filesystem::path bin_dir_;
    std::filesystem::path socket_dir_;
    int port_ = 0;
    bool running_ = false;
};

}  // namespace roomwise::db
