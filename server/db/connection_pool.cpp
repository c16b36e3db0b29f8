#include "db/connection_pool.hpp"

#include <algorithm>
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
        long found = -1;
        if (waiters_.empty()) {  // nobody queued ahead of us: take a free slot if there is one
            for (std::size_t i = 0; i < busy_.size(); ++i) {
                if (!busy_[i]) {
                    found = static_cast<long>(i);
                    break;
                }
            }
        }
        if (found < 0) {
            Waiter me;
            waiters_.push_back(&me);
            const auto deadline = std::chrono::steady_clock::now() + config_.acquire_timeout;
            while (me.slot < 0) {
                if (me.cv.wait_until(lock, deadline) == std::cv_status::timeout && me.slot < 0) {
                    std::erase(waiters_, &me);
                    throw DatabaseUnavailable("no free database connection within " +
                                              std::to_string(config_.acquire_timeout.count()) +
                                              " ms (pool size " + std::to_string(config_.size) +
                                              ")");
                }
            }
            found = me.slot;  // handed over by release(), already marked busy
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

std::size_t ConnectionPool::waiting() const {
    std::lock_guard lock(mu_);
    return waiters_.size();
}

void ConnectionPool::release(std::size_t slot) {
    {
        std::lock_guard lock(mu_);
        auto& c = conns_[slot];
        // A connection returned mid-transaction (an exception skipped ROLLBACK) or broken is
        // dropped; the next acquire opens a fresh one.
        if (c && (!c->is_ok() || c->in_transaction())) c.reset();
        if (waiters_.empty()) {
            busy_[slot] = false;
            return;
        }
        // Hand the slot straight to the oldest waiter: nobody can take it in between.
        Waiter* next = waiters_.front();
        waiters_.pop_front();
        next->slot = static_cast<long>(slot);
        next->cv.notify_one();  // under the lock: `next` lives on its thread's stack
    }
}

}  // namespace roomwise::db
