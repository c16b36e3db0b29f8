#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "services/latency_histogram.hpp"

namespace roomwise::app {

/// One (status, type) group of tasks, with the names the database uses.
struct TaskCountSample {
    std::string status;  ///< e.g. "Pending", "RanToCompletion"
    std::string type;    ///< e.g. "Execute", "GatherEnvironmentInfo", "Charging"
    std::int64_t count = 0;
};

/// What one scrape reports.
struct MetricsSample {
    std::size_t connected_robots = 0;
    std::uint64_t measurements_ingested = 0;
    /// Measurements refused since start, by reason label (services::to_string).
    std::vector<std::pair<std::string, std::uint64_t>> measurements_rejected;
    std::size_t event_streams = 0;  ///< open dashboard streams (GET /events)
    bool tasks_known = false;       ///< false: the database could not be asked
    std::vector<TaskCountSample> tasks;
    /// Tasks that missed their deadline (domain::missed_deadline); read with `tasks`.
    std::int64_t deadline_misses = 0;
    std::size_t robot_streams = 0;             ///< open RobotLink streams
    std::uint64_t database_errors = 0;         ///< db::infrastructure_errors_total()
    const services::LatencyHistogram* task_request_latency = nullptr;
    std::uint64_t snapshot_loads = 0;   ///< allocation snapshots read from the database
    std::uint64_t snapshot_shared = 0;  ///< task requests answered from another's snapshot
    /// Where the task requests' time went: (stage, histogram), e.g. ("snapshot", ...).
    std::vector<std::pair<std::string, const services::LatencyHistogram*>> task_request_stages;
};

/// Prometheus text exposition of the server's counters (prometheus-cpp's TextSerializer).
class Metrics {
public:
    [[nodiscard]] std::string render(const MetricsSample& sample) const;
};

}  // namespace roomwise::app
