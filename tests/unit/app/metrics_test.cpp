// The Prometheus exposition of /metrics: histogram buckets are cumulative, labelled stages
// carry their label on every series, and the text parses line by line.
#include "app/metrics.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>

namespace roomwise::app {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace std::chrono_literals;

TEST(MetricsTest, RequestHistogramIsCumulative) {
    services::LatencyHistogram h;
    h.record(0.5ms);   // <= 1 ms
    h.record(3ms);     // <= 5 ms
    h.record(30ms);    // <= 50 ms
    MetricsSample s;
    s.task_request_latency = &h;
    const auto text = Metrics{}.render(s);
    EXPECT_THAT(text, HasSubstr("roomwise_task_request_seconds_bucket{le=\"0.001\"} 1\n"));
    EXPECT_THAT(text, HasSubstr("roomwise_task_request_seconds_bucket{le=\"0.005\"} 2\n"));
    EXPECT_THAT(text, HasSubstr("roomwise_task_request_seconds_bucket{le=\"0.02\"} 2\n"));
    EXPECT_THAT(text, HasSubstr("roomwise_task_request_seconds_bucket{le=\"0.05\"} 3\n"));
    EXPECT_THAT(text, HasSubstr("roomwise_task_request_seconds_bucket{le=\"+Inf\"} 3\n"));
    EXPECT_THAT(text, HasSubstr("roomwise_task_request_seconds_count 3\n"));
    EXPECT_THAT(text, HasSubstr("roomwise_task_request_seconds_sum 0.0335\n"));
    EXPECT_THAT(text, Not(HasSubstr("roomwise_task_request_stage_seconds")));
}

TEST(MetricsTest, StagesAreLabelledSeries) {
    services::LatencyHistogram snapshot;
    services::LatencyHistogram claim;
    snapshot.record(2ms);
    claim.record(200ms);
    claim.record(4ms);
    MetricsSample s;
    s.task_request_stages = {{"snapshot", &snapshot}, {"claim", &claim}};
    const auto text = Metrics{}.render(s);
    EXPECT_THAT(text, HasSubstr("# TYPE roomwise_task_request_stage_seconds histogram\n"));
    EXPECT_THAT(text,
                HasSubstr("roomwise_task_request_stage_seconds_bucket{stage=\"snapshot\",le=\"0.0025\"} 1\n"));
    EXPECT_THAT(text,
                HasSubstr("roomwise_task_request_stage_seconds_bucket{stage=\"claim\",le=\"0.005\"} 1\n"));
    EXPECT_THAT(text,
                HasSubstr("roomwise_task_request_stage_seconds_bucket{stage=\"claim\",le=\"0.25\"} 2\n"));
    EXPECT_THAT(text, HasSubstr("roomwise_task_request_stage_seconds_count{stage=\"claim\"} 2\n"));
    EXPECT_THAT(text, HasSubstr("roomwise_task_request_stage_seconds_sum{stage=\"snapshot\"} 0.002\n"));
    // One TYPE line for the family, not one per stage.
    const auto first = text.find("# TYPE roomwise_task_request_stage_seconds");
    EXPECT_EQ(text.find("# TYPE roomwise_task_request_stage_seconds", first + 1), std::string::npos);
}

TEST(MetricsTest, DeadlineMissesAreACounterBesideTheTaskCounts) {
    MetricsSample s;
    s.tasks_known = true;
    s.deadline_misses = 4;
    const auto text = Metrics{}.render(s);
    EXPECT_THAT(text, HasSubstr("# TYPE roomwise_task_deadline_misses_total counter\n"));
    EXPECT_THAT(text, HasSubstr("roomwise_task_deadline_misses_total 4\n"));
    // Not reported while the database could not be asked.
    s.tasks_known = false;
    EXPECT_THAT(Metrics{}.render(s), Not(HasSubstr("roomwise_task_deadline_misses_total")));
}

}  // namespace
}  // namespace roomwise::app
