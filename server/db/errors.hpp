#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "absl/status/status.h"
#include "services/ports/store_errors.hpp"
#include "services/ports/task_store.hpp"

namespace roomwise::db {

/// The database cannot be reached: connection refused or lost, server shutting down, pool
/// exhausted past its timeout. Broken infrastructure, so an exception (STYLE.md "Errors"); it is
/// the ports' services::StoreUnavailable, which the API edge maps to gRPC UNAVAILABLE.
class DatabaseUnavailable : public services::StoreUnavailable {
public:
    using services::StoreUnavailable::StoreUnavailable;
};

/// PostgreSQL rejected a statement. Repositories turn the expected classes (constraint
/// violations, serialization failures) into absl::Status values with `status_from`; anything
/// else (syntax error, missing table) is a bug and propagates, as the ports'
/// services::StoreFailure carrying the status of `status_from`.
class DatabaseError : public services::StoreFailure {
public:
    DatabaseError(std::string sqlstate, const std::string& message);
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

/// The ports' mapping (services/ports/store_errors.hpp), under the names the app layer uses.
using services::infrastructure_errors_total;
using services::status_from_current_exception;

/// True for the status a claim returns when another server or thread took the task first
/// (ABORTED); the caller re-reads the snapshot and decides again (services::is_lost_race).
using services::is_lost_race;

}  // namespace roomwise::db
