// ConnectionPool against the embedded cluster: waiters are served in arrival order, and a
// waiter that times out leaves the queue without taking a connection from the next one.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "db/connection_pool.hpp"
#include "db/errors.hpp"
#include "pg_fixture.hpp"

namespace roomwise::db::testing {
namespace {

using namespace std::chrono_literals;

ConnectionPoolConfig one_connection(std::chrono::milliseconds timeout = 5000ms) {
    return {PgEnvironment::get().postgres().connection_url(), 1, timeout};
}

TEST(ConnectionPoolTest, WaitersAreServedFirstComeFirstServed) {
    ConnectionPool pool(one_connection());
    std::vector<int> order;
    std::mutex mu;
    std::vector<std::thread> waiters;
    {
        auto held = pool.acquire();
        for (int i = 0; i < 6; ++i) {
            waiters.emplace_back([&, i] {
                auto c = pool.acquire();
                std::lock_guard lock(mu);
                order.push_back(i);
            });
            // Waiter i queues before i + 1 arrives.
            while (pool.waiting() < static_cast<std::size_t>(i + 1)) std::this_thread::sleep_for(1ms);
        }
    }  // release: the queue drains in order
    for (auto& t : waiters) t.join();
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

TEST(ConnectionPoolTest, TimedOutWaiterLeavesTheQueue) {
    ConnectionPool pool(one_connection(200ms));
    std::optional<PooledConnection> held;
    held.emplace(pool.acquire());
    EXPECT_THROW((void)pool.acquire(), DatabaseUnavailable);  // times out and is dequeued
    std::atomic<bool> later_got_it{false};
    std::thread later([&] {
        auto c = pool.acquire();
        later_got_it = true;
    });
    while (pool.waiting() < 1) std::this_thread::sleep_for(1ms);
    EXPECT_FALSE(later_got_it.load());
    held.reset();  // handed to `later`, not to the waiter that gave up
    later.join();
    EXPECT_TRUE(later_got_it.load());
    auto again = pool.acquire();  // and free again afterwards
    EXPECT_TRUE(again->is_ok());
}

}  // namespace
}  // namespace roomwise::db::testing
