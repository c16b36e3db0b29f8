#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <mutex>
#include <string>

#include "security/token_bucket.hpp"

namespace roomwise::security {

/// Request rates per client: one TokenBucket per client key (a token's name, or the peer
/// address of a caller without one). Thread-safe.
class RateLimiter {
public:
    struct Options {
        double rate_per_s = 50.0;  ///< sustained requests per second per client; 0: no limit
        double burst = 100.0;      ///< requests a client may make at once
        /// Clients remembered at most; beyond it, idle (full) buckets are forgotten, and if
        /// none is idle the newcomers share one bucket.
        std::size_t max_clients = 10000;
    };
    struct Decision {
        bool allowed = true;
        std::chrono::duration<double> retry_after{0};  ///< when not allowed
    };

    explicit RateLimiter(Options options);

    /// Counts one request of `client` at `now`.
    Decision check(const std::string& client, TokenBucket::Instant now);

    [[nodiscard]] const Options& options() const { return options_; }
    [[nodiscard]] std::size_t clients() const;

private:
    Options options_;
    mutable std::mutex mu_;
    std::map<std::string, TokenBucket> buckets_;
};

}  // namespace roomwise::security
