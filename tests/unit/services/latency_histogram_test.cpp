// The stage histograms: buckets fine enough for a p99 (issue 19), and the interpolated quantile
// the fleet benchmark prints from them.
#include "services/latency_histogram.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <vector>

namespace roomwise::services {
namespace {

using namespace std::chrono_literals;

TEST(LatencyHistogramTest, BucketsAreAtMost1_28xApart) {
    for (std::size_t i = 1; i < LatencyHistogram::kBounds.size(); ++i) {
        EXPECT_GT(LatencyHistogram::kBounds[i], LatencyHistogram::kBounds[i - 1]);
        EXPECT_LE(LatencyHistogram::kBounds[i] / LatencyHistogram::kBounds[i - 1], 1.281) << i;
    }
    EXPECT_LE(LatencyHistogram::kBounds.front(), 0.0001);
    EXPECT_GE(LatencyHistogram::kBounds.back(), 5.0);
}

TEST(LatencyHistogramTest, QuantileIsWithinItsBucket) {
    LatencyHistogram h;
    for (int i = 0; i < 99; ++i) h.record(1ms);
    h.record(14ms);  // the 100th: p99 falls on the 99th observation, p100 on this one
    EXPECT_NEAR(h.quantile(0.5), 0.001, 0.001 * 0.25);
    EXPECT_NEAR(h.quantile(0.99), 0.001, 0.001 * 0.25);
    const double p100 = h.quantile(1.0);
    EXPECT_GE(p100, 0.0125);
    EXPECT_LE(p100, 0.016 + 1e-12);
}

TEST(LatencyHistogramTest, SlowTailShowsInTheP99) {
    LatencyHistogram h;
    for (int i = 0; i < 95; ++i) h.record(2ms);
    for (int i = 0; i < 5; ++i) h.record(30ms);
    const double p99 = h.quantile(0.99);
    EXPECT_GT(p99, 0.025);
    EXPECT_LE(p99, 0.0315);
}

TEST(LatencyHistogramTest, EmptyAndOverflow) {
    LatencyHistogram h;
    EXPECT_LT(h.quantile(0.99), 0);
    h.record(20s);  // above the last bucket: reported as the last bound
    EXPECT_DOUBLE_EQ(h.quantile(0.99), LatencyHistogram::kBounds.back());
}

TEST(LatencyHistogramTest, BucketQuantileInterpolates) {
    const std::vector<double> bounds{1.0, 2.0, 4.0};
    const std::vector<double> cum{0.0, 10.0, 20.0};
    EXPECT_DOUBLE_EQ(bucket_quantile(bounds, cum, 20.0, 0.25), 1.5);
    EXPECT_DOUBLE_EQ(bucket_quantile(bounds, cum, 20.0, 0.75), 3.0);
    EXPECT_DOUBLE_EQ(bucket_quantile(bounds, cum, 0.0, 0.5), -1.0);
}

}  // namespace
}  // namespace roomwise::services
