#pragma once

#include <chrono>

namespace roomwise::security {

/// A token bucket: holds up to `burst` tokens, refilled at `rate_per_s` tokens per second of
/// steady (wall) time; each request takes one. Time comes in as an argument, so a test drives
/// it with made-up instants. Not thread-safe (RateLimiter locks around it).
class TokenBucket {
public:
    using Instant = std::chrono::steady_clock::time_point;

    /// Starts full at `now`. Preconditions: rate_per_s > 0, burst >= 1.
    TokenBucket(double rate_per_s, double burst, Instant now);

    /// Takes one token if there is one at `now`.
    bool try_take(Instant now);

    /// How long from `now` until a token is there (zero if one is).
    [[nodiscard]] std::chrono::duration<double> wait_time(Instant now) const;

    /// Whether the bucket is full at `now` (an idle client; its state can be forgotten).
    [[nodiscard]] bool full(Instant now) const;

private:
    [[nodiscard]] double tokens_at(Instant now) const;

    double rate_per_s_;
    double burst_;
    double tokens_;
    Instant last_;
};

}  // namespace roomwise::security
