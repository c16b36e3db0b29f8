#include "db/connection_pool.hpp"

#include <stdexcept>

#include "db/errors.hpp"

namespace roomwise::db {

PooledConnection::~PooledConnection() {
    if (pool_) pool_->release(slot_);
}

ConnectionPool::ConnectionPool(ConnectionPoolConfig config)
    : config_(std::move(config)), conns_(config_.size), busy_(config_.size, false) {
    if (config_.size == 0) throw std::invalid_argument("ConnectionPool: size must be >= 1");
}

PooledConnection ConnectionPool::acquire() {
    std::size_t slot = 0;
    {
        std::unique_lock lock(mu_);
        const auto deadline = std::chrono::steady_clock::now() + config_.acquire_timeout;
        auto free_slot = [&] {
            for (std::size_t i = 0; i < busy_.size(); ++i) {
                if (!busy_[i]) return static_cast<long>(i);
            }
            return -1L;
        };
        long found = -1;
        while ((found = free_slot()) < 0) {
            if (cv_.wait_until(lock, deadline) == std::cv_status::timeout && free_slot() < 0) {
                throw DatabaseUnavailable("no free database connection within " +
                                          std::to_string(config_.acquire_timeout.count()) +
                                          " ms (pool size " + std::to_string(config_.size) + ")");
            }
        }
        slot = static_cast<std::size_t>(found);
        busy_[slot] = true;
    }
    // Connect outside the lock: it may take a while and other slots stay usable.
    try {
        auto& c = conns_[slot];
        if (!c) {
            c = Connection::connect(config_.url);
        } else if (!c->is_ok()) {
            c->reset();
        }
        return PooledConnection(this, slot, c.get());
    } catch (...) {
        release(slot);
        throw;
    }
}

void ConnectionPool::release(std::size_t slot) {
    {
        std::lock_guard lock(mu_);
        auto& c = conns_[slot];
        // A connection returned mid-transaction (an exception skipped ROLLBACK) or broken is
        // dropped; the next acquire opens a fresh one.
        if (c && (!c->is_ok() || c->in_transaction())) c.reset();
        busy_[slot] = false;
    }
    cv_.notify_one();
}

}  // namespace roomwise::db
