#pragma once

#include <type_traits>
#include <utility>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "db/connection_pool.hpp"
#include "db/errors.hpp"
#include "db/transaction.hpp"

namespace roomwise::db {

namespace detail {
inline bool result_ok(const absl::Status& s) { return s.ok(); }
template <class T>
bool result_ok(const absl::StatusOr<T>& s) {
    return s.ok();
}
}  // namespace detail

/// Runs `body(Transaction&)` in one transaction on a pooled connection; `body` returns
/// absl::Status or absl::StatusOr<T>. Commits when the result is OK, rolls back otherwise.
/// Serialization failures and deadlocks are retried (3 attempts); constraint violations become
/// the status of `status_from`. DatabaseUnavailable propagates.
template <class Body>
auto run_transaction(ConnectionPool& pool, Body&& body,
                     Isolation isolation = Isolation::kReadCommitted, bool read_only = false)
    -> std::invoke_result_t<Body&, Transaction&> {
    constexpr int kAttempts = 3;
    for (int attempt = 1;; ++attempt) {
        try {
            auto conn = pool.acquire();
            Transaction tx(*conn, isolation, read_only);
            auto result = body(tx);
            if (detail::result_ok(result)) tx.commit();
            return result;
        } catch (const DatabaseError& e) {
            if (e.is_retryable() && attempt < kAttempts) continue;
            if (e.is_data_error() || e.is_retryable()) return status_from(e);
            throw;
        }
    }
}

/// Runs `body(Connection&)` on a pooled connection outside a transaction block, for work that is
/// one statement (its own implicit transaction: one round trip, no BEGIN/COMMIT). Errors are
/// mapped as in run_transaction: serialization failures and deadlocks retried (3 attempts),
/// data errors returned as a status, DatabaseUnavailable propagated.
template <class Body>
auto run_statement(ConnectionPool& pool, Body&& body)
    -> std::invoke_result_t<Body&, Connection&> {
    constexpr int kAttempts = 3;
    for (int attempt = 1;; ++attempt) {
        try {
            auto conn = pool.acquire();
            return body(*conn);
        } catch (const DatabaseError& e) {
            if (e.is_retryable() && attempt < kAttempts) continue;
            if (e.is_data_error() || e.is_retryable()) return status_from(e);
            throw;
        }
    }
}

}  // namespace roomwise::db
