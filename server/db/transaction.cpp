#include "db/transaction.hpp"

namespace roomwise::db {
namespace {
inline constexpr Statement kBeginReadCommitted{"begin", "BEGIN ISOLATION LEVEL READ COMMITTED"};
inline constexpr Statement kBeginRepeatableRead{"begin", "BEGIN ISOLATION LEVEL REPEATABLE READ"};
inline constexpr Statement kBeginSerializable{"begin", "BEGIN ISOLATION LEVEL SERIALIZABLE"};
inline constexpr Statement kBeginReadOnly{"begin",
                                          "BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY"};
inline constexpr Statement kCommit{"commit", "COMMIT"};
inline constexpr Statement kRollback{"rollback", "ROLLBACK"};
}  // namespace

Transaction::Transaction(Connection& conn, Isolation isolation, bool read_only) : conn_(conn) {
    if (read_only) {
        conn_.exec(kBeginReadOnly);
        return;
    }
    switch (isolation) {
        case Isolation::kReadCommitted:
            conn_.exec(kBeginReadCommitted);
            break;
        case Isolation::kRepeatableRead:
            conn_.exec(kBeginRepeatableRead);
            break;
        case Isolation::kSerializable:
            conn_.exec(kBeginSerializable);
            break;
    }
}

Transaction::~Transaction() {
    if (done_) return;
    try {
        rollback();
    } catch (...) {
        // The connection is broken; the pool drops it on release.
    }
}

void Transaction::commit() {
    done_ = true;  // a failed COMMIT leaves nothing to roll back
    conn_.exec(kCommit);
}

void Transaction::rollback() {
    done_ = true;
    if (conn_.is_ok()) conn_.exec(kRollback);
}

}  // namespace roomwise::db
