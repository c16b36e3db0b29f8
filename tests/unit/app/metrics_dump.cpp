// Prints /metrics for a fixed sample (server) or the bridge's counters, for
// metrics_parse_test.py, which parses it with the Prometheus client's own text parser.
#include <chrono>
#include <cstring>
#include <iostream>

#include "app/metrics.hpp"
#include "vda5050_bridge/message_counter.hpp"

int main(int argc, char** argv) {
    using namespace std::chrono_literals;
    if (argc == 2 && std::strcmp(argv[1], "bridge") == 0) {
        roomwise::vda5050::MessageCounter c;
        c.accepted(roomwise::vda5050::Topic::kState);
        c.accepted(roomwise::vda5050::Topic::kState);
        c.rejected(roomwise::vda5050::Topic::kState, roomwise::vda5050::RejectReason::kNotJson);
        c.refused_to_publish(roomwise::vda5050::Topic::kOrder);
        c.sensor_reading(true);
        c.sensor_reading(false);
        c.sensor_reading(false);
        std::cout << c.exposition();
        return 0;
    }
    roomwise::services::LatencyHistogram request;
    request.record(0.5ms);
    request.record(3ms);
    request.record(30ms);
    request.record(7s);  // above every bound: only +Inf
    roomwise::services::LatencyHistogram snapshot;
    roomwise::services::LatencyHistogram claim;
    snapshot.record(2ms);
    claim.record(200ms);
    claim.record(4ms);
    roomwise::app::MetricsSample s;
    s.connected_robots = 3;
    s.measurements_ingested = 42;
    s.measurements_rejected = {{"unknown_door", 2}, {"too_old", 0}};
    s.event_streams = 1;
    s.tasks_known = true;
    // A label value that needs escaping in the exposition format.
    s.tasks = {{"Pending", "Execute", 5}, {"Odd \"quoted\" \\ status", "Charging", 1}};
    s.robot_streams = 4;
    s.database_errors = 7;
    s.task_request_latency = &request;
    s.snapshot_loads = 11;
    s.snapshot_shared = 9;
    s.task_request_stages = {{"snapshot", &snapshot}, {"claim", &claim}};
    std::cout << roomwise::app::Metrics{}.render(s);
    return 0;
}
