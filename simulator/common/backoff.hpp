#pragma once

#include <algorithm>
#include <chrono>
#include <random>

namespace roomwise::common {

/// Exponential backoff with full jitter for reconnects: the n-th delay is uniform in
/// [initial/2, min(max, initial * 2^n)].
class Backoff {
public:
    Backoff(std::chrono::milliseconds initial, std::chrono::milliseconds max, unsigned seed)
        : initial_(initial), max_(max), current_(initial), rng_(seed) {}

    /// The next delay to wait before retrying; doubles the ceiling.
    [[nodiscard]] std::chrono::milliseconds next() {
        const auto ceiling = current_;
        current_ = std::min(max_, current_ * 2);
        std::uniform_int_distribution<long long> d(initial_.count() / 2, ceiling.count());
        return std::chrono::milliseconds{d(rng_)};
    }
    /// After a success: start again from the initial delay.
    void reset() { current_ = initial_; }

private:
    std::chrono::milliseconds initial_;
    std::chrono::milliseconds max_;
    std::chrono::milliseconds current_;
    std::mt19937 rng_;
};

}  // namespace roomwise::common
