#include "app/metrics.hpp"

#include "absl/strings/str_cat.h"

namespace roomwise::app {
namespace {

/// One histogram's buckets, sum and count; `labels` is "" or e.g. `stage="claim",`.
void append_histogram(std::string& out, const std::string& name, const std::string& labels,
                      const services::LatencyHistogram& h) {
    for (std::size_t i = 0; i < services::LatencyHistogram::kBounds.size(); ++i) {
        absl::StrAppend(&out, name, "_bucket{", labels, "le=\"",
                        services::LatencyHistogram::kBounds[i], "\"} ", h.cumulative(i), "\n");
    }
    const std::string plain = labels.empty() ? "" : "{" + labels.substr(0, labels.size() - 1) + "}";
    absl::StrAppend(&out, name, "_bucket{", labels, "le=\"+Inf\"} ", h.count(), "\n", name, "_sum",
                    plain, " ", h.sum_seconds(), "\n", name, "_count", plain, " ", h.count(), "\n");
}

}  // namespace

std::string Metrics::render(const MetricsSample& sample) const {
    std::string out = absl::StrCat(
        "# HELP roomwise_connected_robots Robots with an open stream.\n"
        "# TYPE roomwise_connected_robots gauge\n"
        "roomwise_connected_robots ",
        sample.connected_robots, "\n",
        "# HELP roomwise_measurements_ingested_total Door measurements stored since start.\n"
        "# TYPE roomwise_measurements_ingested_total counter\n"
        "roomwise_measurements_ingested_total ",
        sample.measurements_ingested, "\n",
        "# HELP roomwise_measurements_rejected_clock_total Measurement batches refused because a "
        "measurement was dated too far after the server's clock or before the horizon.\n"
        "# TYPE roomwise_measurements_rejected_clock_total counter\n"
        "roomwise_measurements_rejected_clock_total ",
        sample.measurements_rejected_clock, "\n",
        "# HELP roomwise_event_streams Open dashboard event streams (GET /events).\n"
        "# TYPE roomwise_event_streams gauge\n"
        "roomwise_event_streams ",
        sample.event_streams, "\n",
        "# HELP roomwise_tasks_up 1 when the task counts below could be read from the database.\n"
        "# TYPE roomwise_tasks_up gauge\n"
        "roomwise_tasks_up ",
        sample.tasks_known ? 1 : 0, "\n",
        "# HELP roomwise_robot_streams Open RobotLink streams.\n"
        "# TYPE roomwise_robot_streams gauge\n"
        "roomwise_robot_streams ",
        sample.robot_streams, "\n",
        "# HELP roomwise_database_errors_total Database failures (unreachable, lost, rejected).\n"
        "# TYPE roomwise_database_errors_total counter\n"
        "roomwise_database_errors_total ",
        sample.database_errors, "\n",
        "# HELP roomwise_snapshot_loads_total Allocation snapshots read from the database.\n"
        "# TYPE roomwise_snapshot_loads_total counter\n"
        "roomwise_snapshot_loads_total ",
        sample.snapshot_loads, "\n",
        "# HELP roomwise_snapshot_shared_total Task-request decisions made on a snapshot another "
        "request loaded.\n"
        "# TYPE roomwise_snapshot_shared_total counter\n"
        "roomwise_snapshot_shared_total ",
        sample.snapshot_shared, "\n");
    if (const auto* h = sample.task_request_latency) {
        absl::StrAppend(&out,
                        "# HELP roomwise_task_request_seconds Time to answer a robot's task request "
                        "(snapshot, decision, claim, trajectory).\n"
                        "# TYPE roomwise_task_request_seconds histogram\n");
        append_histogram(out, "roomwise_task_request_seconds", "", *h);
    }
    if (!sample.task_request_stages.empty()) {
        absl::StrAppend(&out,
                        "# HELP roomwise_task_request_stage_seconds Time of each stage of a task "
                        "request: snapshot load, decision (with its wait), claim transactions, "
                        "trajectory planning.\n"
                        "# TYPE roomwise_task_request_stage_seconds histogram\n");
        for (const auto& [stage, h] : sample.task_request_stages) {
            append_histogram(out, "roomwise_task_request_stage_seconds",
                             absl::StrCat("stage=\"", stage, "\","), *h);
        }
    }
    if (!sample.tasks_known) return out;
    // Label values come from the database's CHECK-constrained enums: no escaping needed.
    absl::StrAppend(&out,
                    "# HELP roomwise_tasks Tasks in the database by status and type.\n"
                    "# TYPE roomwise_tasks gauge\n");
    for (const auto& t : sample.tasks) {
        absl::StrAppend(&out, "roomwise_tasks{status=\"", t.status, "\",type=\"", t.type, "\"} ",
                        t.count, "\n");
    }
    return out;
}

}  // namespace roomwise::app
