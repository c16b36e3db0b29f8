#pragma once

#include <cstdint>
#include <stdexcept>

#include "absl/status/status.h"

/// How a store (services/ports) reports broken infrastructure. Expected failures are status
/// values of the port's methods; these exceptions are for what no caller can handle but the
/// API edge, which answers them with one mapping (status_from_current_exception). The adapters
/// throw these types or ones derived from them (db::DatabaseUnavailable, db::DatabaseError), so
/// nothing above the ports names an implementation's error.
namespace roomwise::services {

/// The store cannot be reached: connection refused or lost, server shutting down, no free
/// connection within its timeout. The API edge answers UNAVAILABLE.
class StoreUnavailable : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The store refused an operation in a way its implementation did not return as a status value
/// (e.g. PostgreSQL rejected a statement). Carries the status the API edge answers with, and
/// whether the fault was the infrastructure's (counted for /metrics) rather than the caller's
/// input (a constraint the request broke).
class StoreFailure : public std::runtime_error {
public:
    /// `status` must not be OK; its message is what().
    StoreFailure(absl::Status status, bool infrastructure);

    [[nodiscard]] const absl::Status& status() const { return status_; }
    [[nodiscard]] bool is_infrastructure() const { return infrastructure_; }

private:
    absl::Status status_;
    bool infrastructure_;
};

/// For the API edge, inside a `catch (...)`: StoreUnavailable -> UNAVAILABLE, StoreFailure ->
/// its status, any other exception -> INTERNAL (its what()).
[[nodiscard]] absl::Status status_from_current_exception();

/// Store failures that were not the caller's fault (StoreUnavailable, and StoreFailure with
/// is_infrastructure()) mapped by status_from_current_exception since the process started;
/// for /metrics.
[[nodiscard]] std::uint64_t infrastructure_errors_total();

}  // namespace roomwise::services
