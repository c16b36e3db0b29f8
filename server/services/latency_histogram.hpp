#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include "prometheus/client_metric.h"
#include "prometheus/histogram.h"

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

/// A latency histogram for /metrics: prometheus-cpp's Histogram over kLatencyBounds, taking
/// std::chrono durations, plus the quantiles the benchmarks print. Thread-safe to record from
/// any thread.
class LatencyHistogram {
public:
    /// Upper bounds of the buckets, seconds.
    static constexpr const auto& kBounds = kLatencyBounds;

    LatencyHistogram() : histogram_(bounds()) {}

    /// kBounds as prometheus-cpp takes them.
    [[nodiscard]] static const prometheus::Histogram::BucketBoundaries& bounds() {
        static const prometheus::Histogram::BucketBoundaries kVector(kBounds.begin(),
                                                                     kBounds.end());
        return kVector;
    }

    void record(std::chrono::duration<double> latency) { histogram_.Observe(latency.count()); }

    /// Cumulative buckets, sum (seconds) and count, unlabelled.
    [[nodiscard]] prometheus::ClientMetric collect() const { return histogram_.Collect(); }

    [[nodiscard]] std::uint64_t count() const { return collect().histogram.sample_count; }
    [[nodiscard]] double sum_seconds() const { return collect().histogram.sample_sum; }

    /// Quantile `q` since start, seconds (bucket_quantile); -1 when empty.
    [[nodiscard]] double quantile(double q) const {
        const auto h = collect().histogram;
        std::array<double, kBounds.size()> cum{};
        for (std::size_t i = 0; i < kBounds.size() && i < h.bucket.size(); ++i) {
            cum[i] = static_cast<double>(h.bucket[i].cumulative_count);
        }
        return bucket_quantile(kBounds, cum, static_cast<double>(h.sample_count), q);
    }

private:
    prometheus::Histogram histogram_;
};

}  // namespace roomwise::services
