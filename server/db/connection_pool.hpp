#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "db/connection.hpp"

namespace roomwise::db {

/// Pool settings; validated by the app.
struct ConnectionPoolConfig {
    std::string url;                                  ///< libpq URL or keyword string
    std::size_t size = 4;                             ///< connections, fixed, >= 1
    std::chrono::milliseconds acquire_timeout{5000};  ///< wait for a free connection
};

class ConnectionPool;

/// A connection borrowed from the pool; returns it when destroyed.
class PooledConnection {
public:
    PooledConnection(ConnectionPool* pool, std::size_t slot, Connection* conn)
        : pool_(pool), slot_(slot), conn_(conn) {}
    PooledConnection(PooledConnection&& o) noexcept
        : pool_(std::exchange(o.pool_, nullptr)), slot_(o.slot_), conn_(o.conn_) {}
    PooledConnection& operator=(PooledConnection&&) = delete;
    PooledConnection(const PooledConnection&) = delete;
    ~PooledConnection();

    Connection& operator*() const { return *conn_; }
    Connection* operator->() const { return conn_; }

private:
    ConnectionPool* pool_;
    std::size_t slot_;
    Connection* conn_;
};

/// A fixed number of connections shared by threads. Connections open lazily; one found broken
/// (server restarted) is reconnected on the next acquire, so a restart costs one failed call.
/// Fair: when all connections are busy, waiters are served first come, first served (a released
/// connection is handed to the oldest waiter), so under load no caller starves while others
/// overtake it. Thread-safe.
class ConnectionPool {
public:
    explicit ConnectionPool(ConnectionPoolConfig config);
    ConnectionPool(const ConnectionPool&) = delete;
    ConnectionPool& operator=(const ConnectionPool&) = delete;

    /// Blocks up to `acquire_timeout` for a free connection. Throws DatabaseUnavailable on timeout
    /// or when (re)connecting fails.
    [[nodiscard]] PooledConnection acquire();

    [[nodiscard]] const ConnectionPoolConfig& config() const { return config_; }
    /// Threads queued in acquire() right now.
    [[nodiscard]] std::size_t waiting() const;

private:
    friend class PooledConnection;
    void release(std::size_t slot);

    /// A thread waiting in acquire(); release() hands it a slot.
    struct Waiter {
        std::condition_variable cv;
        long slot = -1;
    };

    ConnectionPoolConfig config_;
    mutable std::mutex mu_;
    std::deque<Waiter*> waiters_;  ///< oldest first
    std::vector<std::unique_ptr<Connection>> conns_;
    std::vector<bool> busy_;
};

}  // namespace roomwise::db
