#pragma once

#include <chrono>

#include "prometheus/client_metric.h"
#include "prometheus/histogram.h"

namespace roomwise::services {

/// A latency histogram for /metrics: prometheus-cpp's Histogram with fixed buckets, taking
/// std::chrono durations. Thread-safe to record from any thread.
class LatencyHistogram {
public:
    LatencyHistogram() : histogram_(bounds()) {}

    /// Upper bounds of the buckets, seconds.
    [[nodiscard]] static const prometheus::Histogram::BucketBoundaries& bounds() {
        static const prometheus::Histogram::BucketBoundaries kBounds{
            0.001, 0.0025, 0.005, 0.01, 0.02, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0};
        return kBounds;
    }

    void record(std::chrono::duration<double> latency) { histogram_.Observe(latency.count()); }

    /// Cumulative buckets, sum (seconds) and count, unlabelled.
    [[nodiscard]] prometheus::ClientMetric collect() const { return histogram_.Collect(); }

private:
    prometheus::Histogram histogram_;
};

}  // namespace roomwise::services
