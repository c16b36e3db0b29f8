#pragma once

#include <cstdint>

#include <stdexcept>
#include <string>

#include "absl/status/status.h"
#include "services/ports/task_store.hpp"

namespace roomwise::db {

/// The database cannot be reached: connection refused or lost, server shutting down, pool
/// exhausted past its timeout. Broken infrastructure, so an exception (STYLE.md "Errors"); the
/// API edge maps it to gRPC UNAVAILABLE with `status_from_current_exception()`.
class DatabaseUnavailable : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// PostgreSQL rejected a statement. Repositories turn the expected classes (constraint
/// violations, serialization failures) into absl::Status values with `status_from`; anything
/// else (syntax error, missing table) is a bug and propagates.
class DatabaseError : public std::runtime_error {
public:
    DatabaseError(std::string sqlstate, const std::string& message)
        : std::runtime_error(message), sqlstate_(std::move(sqlstate)) {}
    /// Five-character SQLSTATE, e.g. "23514" for check_violation.
    [[nodiscard]] const std::string& sqlstate() const { return sqlstate_; }
    /// Constraint violation (class 23) or bad data (class 22): the caller's input was wrong.
    [[nodiscard]] bool is_data_error() const;
    /// Serialization failure or deadlock: retrying the transaction may succeed.
    [[nodiscard]] bool is_retryable() const;

private:
    std::string sqlstate_;
};

/// SQLSTATE -> status code: 23505 ALREADY_EXISTS, 23503 FAILED_PRECONDITION (a referenced row is
/// missing or still referenced), other 23xxx and 22xxx INVALID_ARGUMENT, 40001/40P01 ABORTED,
/// everything else INTERNAL. The message keeps PostgreSQL's text (it names the constraint).
[[nodiscard]] absl::Status status_from(const DatabaseError& e);

/// For the API edge, inside a `catch (...)`: DatabaseUnavailable -> UNAVAILABLE, DatabaseError ->
/// `status_from`, any other exception -> INTERNAL.
[[nodiscard]] absl::Status status_from_current_exception();

/// Database failures that were not the caller's fault (unreachable, lost connection, rejected
/// statements other than constraint violations) mapped by status_from_current_exception since
/// the process started; for /metrics.
[[nodiscard]] std::uint64_t infrastructure_errors_total();

/// True for the status a claim returns when another server or thread took the task first
/// (ABORTED); the caller re-reads the snapshot and decides again (services::is_lost_race).
using services::is_lost_race;

}  // namespace roomwise::db
