#include "app/operational_routes.hpp"

#include "absl/strings/str_cat.h"
#include "app/ground_truth.hpp"
#include "db/errors.hpp"
#include "gateway/gateway.hpp"
#include "gateway/http_guard.hpp"
#include "security/access_policy.hpp"

namespace roomwise::app {
namespace {

/// Escapes a CSV field for a JSON string (the truth file holds names without quotes, but a
/// hand-edited file must not break the document).
std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
    return out + "\"";
}

MetricsSample sample(const OperationalParts& p, std::size_t event_streams) {
    MetricsSample s;
    s.connected_robots = p.robot_link.connected();
    s.measurements_ingested = p.recorder.ingested();
    for (auto reason :
         {services::MeasurementRejection::kUnknownDoor, services::MeasurementRejection::kBadTime,
          services::MeasurementRejection::kInFuture, services::MeasurementRejection::kTooOld}) {
        s.measurements_rejected.emplace_back(std::string(services::to_string(reason)),
                                             p.recorder.rejected(reason));
    }
    s.event_streams = event_streams;
    s.robot_streams = p.robot_link.streams();
    s.database_errors = db::infrastructure_errors_total();
    s.task_request_latency = &p.robot_link.request_latency();
    s.snapshot_loads = p.dispatcher.snapshots().loads();
    s.snapshot_shared = p.dispatcher.snapshots().shared();
    for (const auto& [stage, h] : p.dispatcher.stages().named()) {
        s.task_request_stages.emplace_back(stage, h);
    }
    try {
        for (const auto& c : p.tasks.count_by_status_and_type()) {
            s.tasks.push_back({std::string(domain::to_string(c.status)),
                               std::string(domain::to_string(c.type)), c.count});
        }
        s.deadline_misses = p.tasks.count_deadline_misses(p.clock.now());
        s.tasks_known = true;
    } catch (...) {
        s.tasks_known = false;  // database away: the other metrics still count
    }
    return s;
}

}  // namespace

std::optional<std::string> truth_json(const std::string& path) {
    auto rows = read_ground_truth(path);
    if (!rows.ok()) return std::nullopt;
    std::string out = R"({"rows":[)";
    for (std::size_t i = 0; i < rows->size(); ++i) {
        const auto& r = (*rows)[i];
        if (i > 0) out += ',';
        out += absl::StrCat(R"({"doorId":)", r.door_id, R"(,"roomId":)", r.room_id,
                            R"(,"roomKind":)", json_string(r.room_kind), R"(,"weekday":)",
                            r.iso_weekday, R"(,"hour":)", r.hour, R"(,"openProbability":)",
                            r.open_probability, "}");
    }
    return out + "]}";
}

void add_operational_routes(gateway::HttpServer& http, const OperationalParts& parts) {
    const auto* p = &parts;
    auto* server = &http;
    http.add_get("/livez", [](const gateway::HttpRequest&) {
        return gateway::HttpResponse{200, "application/json", R"({"status":"ok"})", {}};
    });
    http.add_get("/readyz", [p](const gateway::HttpRequest&) {
        if (p->ready()) {
            return gateway::HttpResponse{200, "application/json", R"({"status":"ready"})", {}};
        }
        return gateway::error_response(14, "database unreachable");
    });
    http.add_get("/metrics", [p, server](const gateway::HttpRequest&) {
        gateway::HttpResponse r;
        r.content_type = "text/plain; version=0.0.4";
        r.body = p->metrics.render(sample(*p, server->open_streams()));
        return r;
    });
    // Live dashboard updates (Server-Sent Events), one shared snapshot per second.
    http.add_event_stream(
        "/events", [p] { return p->dashboard.json(); }, std::chrono::seconds(1),
        kMaxEventStreams,
        [p](const gateway::HttpRequest& req) {
            return gateway::admit_http(p->authorizer, req, security::http_resource::kEvents);
        });
    // The simulator's ground truth, when the server was told where it is (--truth-file).
    http.add_get("/truth.json", [p](const gateway::HttpRequest& req) {
        if (auto refused = gateway::admit_http(p->authorizer, req, security::http_resource::kTruth)) {
            return *refused;
        }
        if (p->truth_file.empty()) {
            return gateway::error_response(5, "no ground truth configured (--truth-file) for " +
                                                  req.path);
        }
        auto json = truth_json(p->truth_file);
        if (!json) {
            return gateway::error_response(
                5, "ground truth file '" + p->truth_file + "' cannot be read");
        }
        return gateway::HttpResponse{200, "application/json", std::move(*json), {}};
    });
}

}  // namespace roomwise::app
