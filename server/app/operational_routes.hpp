#pragma once

#include <functional>
#include <string>

#include "api/robot_link_service.hpp"
#include "app/dashboard_snapshot.hpp"
#include "app/metrics.hpp"
#include "db/task_repository.hpp"
#include "gateway/http_server.hpp"
#include "security/request_authorizer.hpp"
#include "services/dispatcher.hpp"
#include "services/fleet_recorder.hpp"

namespace roomwise::app {

/// What the operational HTTP routes read.
struct OperationalParts {
    std::function<bool()> ready;  ///< the database answered the last housekeeping round
    const api::RobotLinkService& robot_link;
    const services::FleetRecorder& recorder;
    const services::Dispatcher& dispatcher;
    db::TaskRepository& tasks;
    const Metrics& metrics;
    DashboardFeed& dashboard;
    const security::RequestAuthorizer& authorizer;
    const domain::Clock& clock;  ///< the server's (simulated) time, for deadline misses
    std::string truth_file;  ///< empty: no ground truth configured
};

/// Dashboard streams open at once (GET /events).
inline constexpr std::size_t kMaxEventStreams = 16;

/// Registers the routes beside the REST API (docs/dashboard.md, docs/operations.md): /livez,
/// /readyz, /metrics (Prometheus), /events (the dashboard's live snapshot, once a second) and
/// /truth.json (the simulator's ground truth, when configured). `parts` must outlive `http`.
void add_operational_routes(gateway::HttpServer& http, const OperationalParts& parts);

/// The simulator's ground truth as `{"rows":[{"doorId":..,"roomId":..,"roomKind":"..",
/// "weekday":..,"hour":..,"openProbability":..}]}`; nullopt when the file cannot be read.
[[nodiscard]] std::optional<std::string> truth_json(const std::string& path);

}  // namespace roomwise::app
