#include "db/errors.hpp"

#include <atomic>
#include <exception>

namespace roomwise::db {
namespace {
std::atomic<std::uint64_t> g_infrastructure_errors{0};
}  // namespace

std::uint64_t infrastructure_errors_total() { return g_infrastructure_errors.load(); }

bool DatabaseError::is_data_error() const {
    return sqlstate_.starts_with("23") || sqlstate_.starts_with("22");
}

bool DatabaseError::is_retryable() const { return sqlstate_ == "40001" || sqlstate_ == "40P01"; }

absl::Status status_from(const DatabaseError& e) {
    const std::string& s = e.sqlstate();
    if (s == "23505") return absl::AlreadyExistsError(e.what());
    if (s == "23503") return absl::FailedPreconditionError(e.what());
    if (e.is_data_error()) return absl::InvalidArgumentError(e.what());
    if (e.is_retryable()) return absl::AbortedError(e.what());
    return absl::InternalError(e.what());
}

absl::Status status_from_current_exception() {
    try {
        throw;
    } catch (const DatabaseUnavailable& e) {
        g_infrastructure_errors.fetch_add(1);
        return absl::UnavailableError(e.what());
    } catch (const DatabaseError& e) {
        if (!e.is_data_error()) g_infrastructure_errors.fetch_add(1);
        return status_from(e);
    } catch (const std::exception& e) {
        return absl::InternalError(e.what());
    } catch (...) {
        return absl::InternalError("unknown exception");
    }
}

}  // namespace roomwise::db
