#include "db/errors.hpp"

namespace roomwise::db {
namespace {

bool is_data_error_state(const std::string& s) {
    return s.starts_with("23") || s.starts_with("22");
}
bool is_retryable_state(const std::string& s) { return s == "40001" || s == "40P01"; }

absl::Status status_of(const std::string& s, const std::string& message) {
    if (s == "23505") return absl::AlreadyExistsError(message);
    if (s == "23503") return absl::FailedPreconditionError(message);
    if (is_data_error_state(s)) return absl::InvalidArgumentError(message);
    if (is_retryable_state(s)) return absl::AbortedError(message);
    return absl::InternalError(message);
}

}  // namespace

// A data error was the caller's input; every other rejection counts as infrastructure.
DatabaseError::DatabaseError(std::string sqlstate, const std::string& message)
    : services::StoreFailure(status_of(sqlstate, message), !is_data_error_state(sqlstate)),
      sqlstate_(std::move(sqlstate)) {}

bool DatabaseError::is_data_error() const { return is_data_error_state(sqlstate_); }

bool DatabaseError::is_retryable() const { return is_retryable_state(sqlstate_); }

absl::Status status_from(const DatabaseError& e) { return e.status(); }

}  // namespace roomwise::db
