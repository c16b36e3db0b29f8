#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <span>

namespace roomwise::services {

/// Upper bounds of a LatencyHistogram's buckets, seconds: the R10 series (ten per decade,
/// each bound 1.25-1.28x the one before) from 0.1 ms to 5 s, so that a p99 read from the buckets
/// is within 28 % of the true one (the old 1-2.5-5 buckets were up to 2.5x apart).
inline constexpr std::array<double, 48> kLatencyBounds{
    0.0001,  0.000125, 0.00016, 0.0002, 0.00025, 0.000315, 0.0004, 0.0005, 0.00063, 0.0008,
    0.001,   0.00125,  0.0016,  0.002,  0.0025,  0.00315,  0.004,  0.005,  0.0063,  0.008,
    0.01,    0.0125,   0.016,   0.02,   0.025,   0.0315,   0.04,   0.05,   0.063,   0.08,
    0.1,     0.125,    0.16,    0.2,    0.25,    0.315,    0.4,    0.5,    0.63,    0.8,
    1.0,     1.25,     1.6,     2.0,    2.5,     3.15,     4.0,    5.0};

/// Quantile `q` (0..1) of bucketed observations, seconds, interpolated linearly inside the
/// bucket that holds it (as Prometheus' histogram_quantile does). `cumulative[i]`: observations
/// <= bounds[i]; `total`: all observations (those above the last bound too, which are reported
/// as the last bound). -1 when there are none.
[[nodiscard]] inline double bucket_quantile(std::span<const double> bounds,
                                            std::span<const double> cumulative, double total,
                                            double q) {
    if (total <= 0 || bounds.empty() || cumulative.size() != bounds.size()) return -1.0;
    const double want = q * total;
    double lower = 0.0;
    double below = 0.0;
    for (std::size_t i = 0; i < bounds.size(); ++i) {
        if (cumulative[i] >= want) {
            const double in_bucket = cumulative[i] - below;
            const double frac = in_bucket > 0 ? (want - below) / in_bucket : 1.0;
            return lower + (bounds[i] - lower) * frac;
        }
        lower = bounds[i];
        below = cumulative[i];
    }
    return bounds.back();
}

/// A fixed-bucket latency histogram in the Prometheus sense (cumulative buckets, sum, count),
/// lock-free to record from any thread.
class LatencyHistogram {
public:
    /// Upper bounds of the buckets, seconds.
    static constexpr const auto& kBounds = kLatencyBounds;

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
    /// Quantile `q` since start, seconds (bucket_quantile); -1 when empty.
    [[nodiscard]] double quantile(double q) const {
        std::array<double, kBounds.size()> cum{};
        for (std::size_t i = 0; i < kBounds.size(); ++i) cum[i] = static_cast<double>(cumulative(i));
        return bucket_quantile(kBounds, cum, static_cast<double>(count()), q);
    }

private:
    std::array<std::atomic<std::uint64_t>, kBounds.size()> counts_{};
    std::atomic<std::uint64_t> count_{0};
    std::atomic<std::uint64_t> sum_us_{0};
};

}  // namespace roomwise::services
