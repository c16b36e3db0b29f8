#include "app/metrics.hpp"


#include "prometheus/metric_family.h"
#include "prometheus/text_serializer.h"

namespace roomwise::app {
namespace {

using prometheus::ClientMetric;
using prometheus::MetricFamily;
using prometheus::MetricType;

MetricFamily family(std::string name, std::string help, MetricType type) {
    return MetricFamily{std::move(name), std::move(help), type, {}};
}

ClientMetric gauge(double value, std::vector<ClientMetric::Label> labels = {}) {
    ClientMetric m;
    m.label = std::move(labels);
    m.gauge.value = value;
    return m;
}

ClientMetric counter(double value, std::vector<ClientMetric::Label> labels = {}) {
    ClientMetric m;
    m.label = std::move(labels);
    m.counter.value = value;
    return m;
}

MetricFamily single(std::string name, std::string help, MetricType type, double value) {
    auto f = family(std::move(name), std::move(help), type);
    f.metric.push_back(type == MetricType::Counter ? counter(value) : gauge(value));
    return f;
}

}  // namespace

std::string Metrics::render(const MetricsSample& sample) const {
    std::vector<MetricFamily> families;
    families.push_back(single("roomwise_connected_robots", "Robots with an open stream.",
                              MetricType::Gauge, static_cast<double>(sample.connected_robots)));
    families.push_back(single("roomwise_measurements_ingested_total",
                              "Door measurements stored since start.", MetricType::Counter,
                              static_cast<double>(sample.measurements_ingested)));
    families.push_back(single("roomwise_event_streams",
                              "Open dashboard event streams (GET /events).", MetricType::Gauge,
                              static_cast<double>(sample.event_streams)));
    families.push_back(single("roomwise_tasks_up",
                              "1 when the task counts below could be read from the database.",
                              MetricType::Gauge, sample.tasks_known ? 1.0 : 0.0));
    families.push_back(single("roomwise_robot_streams", "Open RobotLink streams.",
                              MetricType::Gauge, static_cast<double>(sample.robot_streams)));
    families.push_back(single("roomwise_database_errors_total",
                              "Database failures (unreachable, lost, rejected).",
                              MetricType::Counter, static_cast<double>(sample.database_errors)));
    families.push_back(single("roomwise_snapshot_loads_total",
                              "Allocation snapshots read from the database.", MetricType::Counter,
                              static_cast<double>(sample.snapshot_loads)));
    families.push_back(single("roomwise_snapshot_shared_total",
                              "Task-request decisions made on a snapshot another request loaded.",
                              MetricType::Counter, static_cast<double>(sample.snapshot_shared)));
    if (!sample.measurements_rejected.empty()) {
        auto f = family("roomwise_measurements_rejected_total",
                        "Door measurements refused since start, by reason.", MetricType::Counter);
        for (const auto& [reason, n] : sample.measurements_rejected) {
            f.metric.push_back(counter(static_cast<double>(n), {{"reason", reason}}));
        }
        families.push_back(std::move(f));
    }
    if (const auto* h = sample.task_request_latency) {
        auto f = family("roomwise_task_request_seconds",
                        "Time to answer a robot's task request (snapshot, decision, claim, "
                        "trajectory).",
                        MetricType::Histogram);
        f.metric.push_back(h->collect());
        families.push_back(std::move(f));
    }
    if (!sample.task_request_stages.empty()) {
        auto f = family("roomwise_task_request_stage_seconds",
                        "Time of each stage of a task request: snapshot load, decision (with its "
                        "wait), claim transactions, trajectory planning.",
                        MetricType::Histogram);
        for (const auto& [stage, h] : sample.task_request_stages) {
            auto m = h->collect();
            m.label.push_back({"stage", stage});
            f.metric.push_back(std::move(m));
        }
        families.push_back(std::move(f));
    }
    if (sample.tasks_known) {
        auto f = family("roomwise_tasks", "Tasks in the database by status and type.",
                        MetricType::Gauge);
        for (const auto& t : sample.tasks) {
            f.metric.push_back(
                gauge(static_cast<double>(t.count), {{"status", t.status}, {"type", t.type}}));
        }
        families.push_back(std::move(f));
        // Derived from the database, so every server reports the fleet's count and it survives
        // restarts; it only grows (a missed task stays missed).
        families.push_back(single("roomwise_task_deadline_misses_total",
                                  "Tasks finished after their deadline or unfinished past it.",
                                  MetricType::Counter,
                                  static_cast<double>(sample.deadline_misses)));
    }
    // The serializer escapes label values and help text as the exposition format requires.
    return prometheus::TextSerializer{}.Serialize(families);
}

}  // namespace roomwise::app
