#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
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
/// Thread-safe.
class ConnectionPool {
public:
    explicit ConnectionPool(ConnectionPoolConfig config);
    ConnectionPool(const ConnectionPool&) = delete;
    ConnectionPool& operator=(const ConnectionPool&) = delete;

    /// Blocks up to `acquire_timeout` for a free connection. Throws DatabaseUnavailable on timeout
    /// or when (re)connecting fails.
    [[nodiscard]] PooledConnection acquire();

    [[nodiscard]] const ConnectionPoolConfig& config() const { return config_; }

private:
    friend class PooledConnection;
    void release(std::size_t slot);

    ConnectionPoolConfig config_;
    std::mutex mu_;
    std::condition_variable cv_;
    std::vector<std::unique_ptr<Connection>> conns_;
    std::vector<bool> busy_;
};

}  // namespace roomwise::db
