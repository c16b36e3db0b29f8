#pragma once

#include <libpq-fe.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "db/pg_text.hpp"
#include "db/result.hpp"
#include "db/statement.hpp"

namespace roomwise::db {

struct PgConnDeleter {
    void operator()(PGconn* c) const { PQfinish(c); }
};
/// Owning handle of a libpq connection.
using PgConnPtr = std::unique_ptr<PGconn, PgConnDeleter>;

/// One libpq connection. Not thread-safe: one thread at a time (the pool hands it out).
/// The session runs with TimeZone=UTC and DateStyle=ISO so timestamps read back as UTC.
class Connection {
public:
    /// Connects to a libpq URL or keyword string ("postgresql:///roomwise?host=/run/x&port=5432").
    /// Throws DatabaseUnavailable when the server cannot be reached.
    static std::unique_ptr<Connection> connect(const std::string& url);

    /// Runs `stmt` with text parameters $1..$n. Throws DatabaseUnavailable if the connection is
    /// lost, DatabaseError if PostgreSQL rejects the statement. Each statement is prepared once
    /// per session (PQprepare, then PQexecPrepared), so PostgreSQL parses it once; transaction
    /// control (BEGIN/COMMIT/ROLLBACK) runs unprepared. When the session turns out not to keep
    /// our statements (one it no longer knows, or a name taken by someone else: a pooler such as
    /// PgBouncer in transaction mode shares backends), it stops preparing until reset().
    template <class... Args>
    Result exec(const Statement& stmt, const Args&... args) {
        std::array<std::optional<std::string>, sizeof...(Args)> params{to_param(args)...};
        return exec_params(stmt, std::span<const std::optional<std::string>>(params));
    }
    Result exec_params(const Statement& stmt, std::span<const std::optional<std::string>> params);

    /// Runs a multi-statement script without parameters (migration files only).
    void exec_script(std::string_view name, const std::string& sql);

    /// False once libpq has seen the connection break.
    [[nodiscard]] bool is_ok() const;
    /// Reconnects a broken connection; throws DatabaseUnavailable on failure.
    void reset();
    /// True while a transaction block is open (or failed and awaiting ROLLBACK).
    [[nodiscard]] bool in_transaction() const;

    [[nodiscard]] PGconn* raw() const { return conn_.get(); }
    /// Requests sent to the server on this connection so far (statements, prepares, scripts),
    /// for tests that count round trips.
    [[nodiscard]] std::uint64_t round_trips() const { return round_trips_; }

private:
    explicit Connection(PgConnPtr c) : conn_(std::move(c)) {}
    void set_session();
    [[noreturn]] void throw_error(std::string_view name, PGresult* r);
    /// The session's name for `stmt`, preparing it on first use; nullptr: run it unprepared.
    const std::string* prepared_name(const Statement& stmt, int n_params);
    void stop_preparing();

    PgConnPtr conn_;
    std::unordered_map<std::string, std::string> prepared_;  ///< SQL text -> statement name
    std::uint64_t prepared_count_ = 0;
    bool prepare_ = true;  ///< false once the session proved it does not keep them
    std::uint64_t round_trips_ = 0;
};

}  // namespace roomwise::db
