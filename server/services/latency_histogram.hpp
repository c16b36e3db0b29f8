#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>

namespace roomwise::services {

/// A fixed-bucket latency histogram in the Prometheus sense (cumulative buckets, sum, count),
/// lock-free to record from any thread.
class LatencyHistogram {
public:
    /// Upper bounds of the buckets, seconds.
    static constexpr std::array<double, 12> kBounds{0.001, 0.0025, 0.005, 0.01, 0.02, 0.05,
                                                    0.1,   0.25,   0.5,   1.0,  2.5,  5.0};

    void record(std::chrono::duration<double> latency) {
        const double s = latency.count();
        for (std::size_t i = 0; i < kBounds.size(); ++i) {
            if (s <= kBounds[i]) {
                counts_[i].fetch_add(1, std::memory_order_relaxed);
                break;
            }
        }
        count_.fetch_add(1, std::memory_order_relaxed);
        sum_us_.fetch_add(static_cast<std::uint64_t>(s * 1e6), std::memory_order_relaxed);
    }

    /// Observations at or below kBounds[i] (cumulative, as Prometheus buckets are).
    [[nodiscard]] std::uint64_t cumulative(std::size_t i) const {
        std::uint64_t n = 0;
        for (std::size_t k = 0; k <= i && k < kBounds.size(); ++k) {
            n += counts_[k].load(std::memory_order_relaxed);
        }
        return n;
    }
    [[nodiscard]] std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }
    [[nodiscard]] double sum_seconds() const {
        return static_cast<double>(sum_us_.load(std::memory_order_relaxed)) / 1e6;
    }

private:
    std::array<std::atomic<std::uint64_t>, kBounds.size()> counts_{};
    std::atomic<std::uint64_t> count_{0};
    std::atomic<std::uint64_t> sum_us_{0};
};

}  // namespace roomwise::services
