#pragma once

#include "db/connection.hpp"

namespace roomwise::db {

/// Transaction isolation levels the repositories use.
enum class Isolation { kReadCommitted, kRepeatableRead, kSerializable };

/// BEGIN on construction; ROLLBACK on destruction unless `commit()` succeeded.
class Transaction {
public:
    explicit Transaction(Connection& conn, Isolation isolation = Isolation::kReadCommitted,
                         bool read_only = false);
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    ~Transaction();

    template <class... Args>
    Result exec(const Statement& stmt, const Args&... args) {
        return conn_.exec(stmt, args...);
    }
    /// COMMIT. Throws like Connection::exec (a deferred constraint can fail here).
    void commit();
    /// ROLLBACK now (also what the destructor does).
    void rollback();

    [[nodiscard]] Connection& connection() const { return conn_; }

private:
    Connection& conn_;
    bool done_ = false;
};

}  // namespace roomwise::db
