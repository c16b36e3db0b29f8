#include "app/server_app.hpp"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server.h>
#include <grpcpp/server_builder.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "allocator/allocator.hpp"
#include "allocator/open_possibility_table.hpp"
#include "api/convert.hpp"
#include "api/environment_service.hpp"
#include "api/guarded_services.hpp"
#include "api/request_guard.hpp"
#include "api/robot_link_service.hpp"
#include "api/task_service.hpp"
#include "api/weights_service.hpp"
#include "app/active_prediction_source.hpp"
#include "app/background_loop.hpp"
#include "app/dashboard_snapshot.hpp"
#include "app/ground_truth.hpp"
#include "app/metrics.hpp"
#include "app/operational_routes.hpp"
#include "app/predictor_setup.hpp"
#include "app/sim_clock_start.hpp"
#include "db/building_repository.hpp"
#include "db/change_listener.hpp"
#include "db/connection_pool.hpp"
#include "db/embedded_postgres.hpp"
#include "db/environment_repository.hpp"
#include "db/errors.hpp"
#include "db/measurement_repository.hpp"
#include "db/migrator.hpp"
#include "db/sim_clock_repository.hpp"
#include "db/task_repository.hpp"
#include "db/weights_repository.hpp"
#include "gateway/gateway.hpp"
#include "gateway/http_server.hpp"
#include "planner/planner.hpp"
#include "security/rate_limiter.hpp"
#include "security/request_authorizer.hpp"
#include "security/token_store.hpp"
#include "services/dispatcher.hpp"
#include "services/fleet_recorder.hpp"
#include "services/housekeeping.hpp"
#include "services/robot_sessions.hpp"
#include "services/task_submission.hpp"
#include "world/world.hpp"

#ifndef ROOMWISE_SOURCE_DIR
#define ROOMWISE_SOURCE_DIR "."
#endif
#ifndef ROOMWISE_WEB_DIR
#define ROOMWISE_WEB_DIR ""
#endif

namespace roomwise::app {
namespace {

std::pair<std::string, int> split_host_port(const std::string& addr) {
    auto colon = addr.rfind(':');
    if (colon == std::string::npos) return {addr, 0};
    return {addr.substr(0, colon), std::atoi(addr.c_str() + colon + 1)};
}

/// Addresses only this machine can reach (an empty HTTP address disables HTTP).
bool is_loopback(const std::string& addr) {
    return addr.empty() || addr.rfind("127.", 0) == 0 || addr.rfind("localhost:", 0) == 0 ||
           addr.rfind("[::1]:", 0) == 0;
}

absl::StatusOr<std::string> read_text_file(const std::string& setting, const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return absl::InvalidArgumentError(absl::StrCat("setting '", setting, "': cannot read '", path, "'"));
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// 128 random bits as hex: the secret marking the in-process gateway's calls.
std::string random_secret() {
    std::random_device rd;
    std::string out;
    for (int i = 0; i < 4; ++i) out += absl::StrCat(absl::Hex(rd(), absl::kZeroPad8));
    return out;
}

/// TLS (and, with a client CA, mutual TLS) for the gRPC port; insecure without a certificate.
/// With a client CA a certificate is requested and verified when sent, not required: users
/// come with tokens, and RobotLink itself insists on a certificate (RequestAuthorizer).
absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> grpc_credentials(const Config& c) {
    if (c.tls_cert.empty()) return grpc::InsecureServerCredentials();
    auto cert = read_text_file("tls-cert", c.tls_cert);
    if (!cert.ok()) return cert.status();
    auto key = read_text_file("tls-key", c.tls_key);
    if (!key.ok()) return key.status();
    grpc::SslServerCredentialsOptions opts(c.tls_client_ca.empty()
                                               ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                                               : GRPC_SSL_REQUEST_CLIENT_CERTIFICATE_AND_VERIFY);
    if (!c.tls_client_ca.empty()) {
        auto ca = read_text_file("tls-client-ca", c.tls_client_ca);
        if (!ca.ok()) return ca.status();
        opts.pem_root_certs = *ca;
    }
    opts.pem_key_cert_pairs.push_back({*key, *cert});
    return grpc::SslServerCredentials(opts);
}

}  // namespace

struct ServerApp::Parts {
    Config config;
    std::unique_ptr<domain::Clock> clock;
    domain::SystemClock wall_clock;  ///< paces the housekeeping loop (wall seconds at any speed)
    v1::ClockInfo clock_info;

    std::unique_ptr<db::EmbeddedPostgres> embedded;
    std::unique_ptr<db::ConnectionPool> pool;
    /// Measurement ingest and robot presence (db_ingest_pool_size > 0), apart from task requests.
    std::unique_ptr<db::ConnectionPool> ingest_pool;
    std::unique_ptr<db::TaskRepository> tasks;
    std::unique_ptr<db::ChangeListener> change_listener;  ///< after tasks: it calls into them
    std::unique_ptr<db::EnvironmentRepository> env;
    std::unique_ptr<db::MeasurementRepository> measurements;
    std::unique_ptr<db::WeightsRepository> weights;

    world::World world;
    std::unique_ptr<planner::Planner> planner;
    std::unique_ptr<allocator::OpenPossibilityTable> table;
    std::unique_ptr<prediction::SharedPredictor> predictor;  ///< null: the allocator reads table
    std::unique_ptr<allocator::Allocator> allocator;
    /// What the allocator reads, as ListDoorPredictions shows it.
    std::unique_ptr<services::DoorPredictionSource> predictions;

    std::mutex model_mu;
    domain::CostModel model;

    /// The dispatcher's latest plan per pending task (derived, per server, not persisted).
    services::PlanBoard plans;
    std::unique_ptr<services::Dispatcher> dispatcher;
    std::unique_ptr<services::TaskSubmission> submission;
    std::unique_ptr<services::FleetRecorder> recorder;
    std::unique_ptr<services::RobotSessions> robot_sessions;
    std::unique_ptr<services::Housekeeping> housekeeping;

    // Security (docs/security.md), before the services that use it.
    std::optional<security::TokenStore> token_store;
    std::unique_ptr<security::RateLimiter> limiter;
    std::unique_ptr<security::RequestAuthorizer> authorizer;
    std::unique_ptr<api::RequestGuard> guard;
    std::shared_ptr<grpc::ServerCredentials> grpc_credentials;
    std::string gateway_secret;  ///< marks the in-process gateway's calls
    double rate_per_s = 0.0;
    bool remote = false;  ///< listening beyond loopback

    std::unique_ptr<api::RobotLinkService> robot_link;
    std::unique_ptr<api::TaskServiceImpl> task_service;
    std::unique_ptr<api::EnvironmentServiceImpl> environment_service;
    std::unique_ptr<api::WeightsServiceImpl> weights_service;
    std::unique_ptr<api::GuardedRobotLink> guarded_robot_link;
    std::unique_ptr<api::GuardedTaskService> guarded_tasks;
    std::unique_ptr<api::GuardedEnvironmentService> guarded_environment;
    std::unique_ptr<api::GuardedWeightsService> guarded_weights;
    std::unique_ptr<grpc::Server> grpc_server;
    int grpc_port = 0;

    std::unique_ptr<gateway::Gateway> gateway;
    std::unique_ptr<gateway::HttpServer> http;
    Metrics metrics;
    std::unique_ptr<DashboardFeed> dashboard;
    std::unique_ptr<OperationalParts> operational;

    std::atomic<bool> stopping{false};
    std::unique_ptr<BackgroundLoop> housekeeping_loop;
};

namespace {
using Parts = ServerApp::Parts;

void configure_logging(const Config& config) {
    spdlog::set_level(spdlog::level::from_str(config.log_level));
    if (config.log_format == "json") {
        spdlog::set_pattern(
            R"({"time":"%Y-%m-%dT%H:%M:%S.%eZ","level":"%l","thread":%t,"msg":"%v"})",
            spdlog::pattern_time_type::utc);
    }
}

/// Tokens, rate limits, TLS credentials. A server that would listen unprotected where others
/// can reach it does not start at all.
absl::Status start_security(Parts* p, const Config& config) {
    if (!config.tokens_file.empty()) {
        auto text = read_text_file("tokens-file", config.tokens_file);
        if (!text.ok()) return text.status();
        auto store = security::TokenStore::parse(*text, config.tokens_file);
        if (!store.ok()) return store.status();
        p->token_store = std::move(*store);
        spdlog::info("{} bearer token(s) from {}", p->token_store->size(), config.tokens_file);
    }
    const bool auth_on = p->token_store.has_value() || !config.tls_client_ca.empty();
    const double rate_per_s = config.rate_limit_per_s.value_or(auth_on ? 50.0 : 0.0);
    p->limiter = std::make_unique<security::RateLimiter>(
        security::RateLimiter::Options{rate_per_s, config.rate_limit_burst, 10000});
    p->authorizer = std::make_unique<security::RequestAuthorizer>(security::RequestAuthorizer::Options{
        p->token_store ? &*p->token_store : nullptr, !config.tls_client_ca.empty(), p->limiter.get()});
    p->rate_per_s = rate_per_s;
    p->gateway_secret = random_secret();
    p->guard = std::make_unique<api::RequestGuard>(*p->authorizer, p->gateway_secret);
    p->remote = !is_loopback(config.grpc_listen) || !is_loopback(config.http_listen);
    if (!p->authorizer->enabled() && p->remote && !config.insecure_allow_remote) {
        return absl::FailedPreconditionError(absl::StrCat(
            "auth is off (no tokens-file, no tls-client-ca), so the server listens on loopback "
            "only, but gRPC '", config.grpc_listen, "' / HTTP '", config.http_listen,
            "' is not a loopback address: configure credentials or set insecure-allow-remote"));
    }
    auto grpc_creds = grpc_credentials(config);
    if (!grpc_creds.ok()) return grpc_creds.status();
    p->grpc_credentials = *grpc_creds;
    return absl::OkStatus();
}

/// Embedded or external PostgreSQL, migrated, and the repositories over it.
absl::Status start_database(Parts* p, const Config& config) {
    // Database.
    std::string url = config.database_url;
    if (url.empty()) {
        db::EmbeddedPostgresConfig pg;
        pg.data_dir = std::filesystem::absolute(std::filesystem::path(config.data_dir) / "pgdata");
        pg.port = config.embedded_pg_port;
        const bool existing = std::filesystem::exists(pg.data_dir / "PG_VERSION");
        spdlog::info("data directory {}: {} embedded PostgreSQL cluster in {}",
                     std::filesystem::absolute(config.data_dir).string(),
                     existing ? "starting the existing" : "creating a NEW, empty", pg.data_dir.string());
        auto embedded = db::EmbeddedPostgres::start(pg);
        if (!embedded.ok()) {
            return absl::Status(embedded.status().code(),
                                absl::StrCat("embedded PostgreSQL: ", embedded.status().message()));
        }
        p->embedded = std::move(*embedded);
        url = p->embedded->connection_url();
        spdlog::info("embedded PostgreSQL ready: psql '{}'", url);
    }
    // Our sessions sign their change notifications (migration 0009), so the listener can tell
    // another server's writes from ours.
    const std::string session_name = db::unique_session_name("roomwise-server");
    db::ConnectionPoolConfig pool_config;
    pool_config.url = db::with_application_name(url, session_name);
    pool_config.size = static_cast<std::size_t>(config.db_pool_size);
    try {
        p->pool = std::make_unique<db::ConnectionPool>(pool_config);
        if (config.db_ingest_pool_size > 0) {
            auto ingest_config = pool_config;
            ingest_config.size = static_cast<std::size_t>(config.db_ingest_pool_size);
            p->ingest_pool = std::make_unique<db::ConnectionPool>(ingest_config);
        }
    } catch (...) {
        return db::status_from_current_exception();
    }
    const std::string migrations =
        config.migrations_dir.empty() ? db::kDefaultMigrationsDir : config.migrations_dir;
    {
        db::Migrator migrator(*p->pool, migrations);
        auto applied = migrator.apply();
        if (!applied.ok()) {
            return absl::Status(applied.status().code(),
                                absl::StrCat("migrations: ", applied.status().message()));
        }
        for (const auto& m : *applied) spdlog::info("applied migration {:04d} {}", m.version, m.name);
    }
    p->tasks = std::make_unique<db::TaskRepository>(*p->pool);
    // Another server's committed writes invalidate our shared snapshot at once (issue 19).
    p->change_listener = std::make_unique<db::ChangeListener>(
        db::ChangeListener::Config{pool_config.url, session_name},
        [tasks = p->tasks.get()] { tasks->note_external_change(); });
    db::ConnectionPool& ingest_pool = p->ingest_pool ? *p->ingest_pool : *p->pool;
    p->env = std::make_unique<db::EnvironmentRepository>(ingest_pool);
    p->measurements =
        std::make_unique<db::MeasurementRepository>(ingest_pool, possibility_learning(config));
    p->weights = std::make_unique<db::WeightsRepository>(*p->pool);
    return absl::OkStatus();
}

/// Wall time for real robots; a scaled simulation clock when asked for. A stored simulation
/// clock is continued, so a restart does not move simulated time backwards.
absl::Status start_clock(Parts* p, const Config& config) {
    if (config.sim_epoch || config.speed != 1.0) {
        // Microseconds, as timestamptz stores them: the clock read back after a restart must
        // be the very clock the agents hold.
        const auto wall = std::chrono::floor<std::chrono::microseconds>(domain::wall_now());
        db::SimClockRepository clocks(*p->pool);
        std::optional<db::SimClockRecord> stored;
        try {
            stored = clocks.get();
        } catch (...) {
            return db::status_from_current_exception();
        }
        std::optional<SimClockParams> previous;
        if (stored) {
            previous = SimClockParams{stored->epoch, stored->wall_anchor, stored->speed,
                                      stored->requested_epoch};
        }
        auto plan = plan_sim_clock_start(previous, config.sim_epoch, config.speed, wall,
                                         config.reset_sim_clock);
        if (!plan.ok()) return plan.status();
        if (plan->turned_back) {
            spdlog::warn("{}", plan->message);
        } else {
            spdlog::info("{}", plan->message);
        }
        const db::SimClockRecord clock{plan->clock.epoch, plan->clock.wall_anchor, plan->clock.speed,
                                       plan->clock.requested_epoch};
        clocks.put(clock);
        auto scaled = std::make_unique<domain::ScaledClock>(clock.epoch, clock.speed, clock.wall_anchor);
        api::to_proto(scaled->epoch(), p->clock_info.mutable_epoch());
        api::to_proto(scaled->wall_anchor(), p->clock_info.mutable_wall_anchor());
        p->clock_info.set_speed(clock.speed);
        p->clock = std::move(scaled);
        spdlog::info("simulated clock at {}x (epoch {})", clock.speed, p->clock_info.epoch().seconds());
    } else {
        p->clock = std::make_unique<domain::SystemClock>();
        p->clock_info.set_speed(1.0);
    }
    return absl::OkStatus();
}

/// The building (loaded into the database) and the planner's roadmap over it.
absl::Status load_world(Parts* p, const Config& config) {
    // Building: validated as a whole, then loaded in one transaction (idempotent).
    const std::string building_path =
        config.building_path.empty()
            ? std::string(ROOMWISE_SOURCE_DIR) + "/simulator/worlds/office/building.yaml"
            : config.building_path;
    auto world = world::load_world(building_path);
    if (!world.ok()) return world.status();
    p->world = std::move(*world);
    {
        db::BuildingRepository buildings(*p->pool);
        auto report = buildings.load_building(p->world.building, config.slot_minutes);
        if (!report.ok()) return report.status();
        spdlog::info("building '{}': {} rooms, {} doors, {} stations", p->world.building.name,
                     p->world.building.rooms.size(), p->world.building.doors.size(),
                     p->world.building.stations.size());
    }

    planner::PlannerConfig pc;
    pc.robot_radius_m = p->world.robot.radius_m.value_or(config.robot_radius_m);
    pc.speed_mps = config.robot_speed_mps;
    pc.turn_rate_radps = config.robot_turn_rate_radps;
    pc.battery = {config.battery_w_position, config.battery_w_angle};
    pc.seed = config.planner_seed;
    p->planner = std::make_unique<planner::Planner>(p->world, pc);
    spdlog::info("roadmap built: {} vertices", p->planner->roadmap_stats().vertices);
    return absl::OkStatus();
}

/// The open-possibility table (learned, or the truth in oracle mode), the predictor and the
/// allocator reading one of them.
absl::Status start_learning(Parts* p, const Config& config) {
    allocator::OpenPossibilityTableConfig tc;
    const auto learning = possibility_learning(config);
    tc.slot_length = learning.slot_length;
    tc.pseudo_count = learning.pseudo_count;
    if (config.oracle) {
        // The truth as a prior that no number of measurements moves: the allocator sees the
        // ground truth, while the database goes on learning as usual (with `learning`: what
        // users query is the same table as without the oracle).
        if (config.truth_file.empty()) {
            return absl::InvalidArgumentError("setting 'oracle' needs 'truth-file'");
        }
        if (config.slot_minutes != 60) {
            return absl::InvalidArgumentError("setting 'oracle' needs hourly slots (slot-minutes 60)");
        }
        tc.pseudo_count = 1e12;
    }
    p->table = std::make_unique<allocator::OpenPossibilityTable>(tc);
    p->table->set_priors(p->world.building);
    std::vector<domain::OpenPossibility> rows;
    if (config.oracle) {
        auto truth = read_ground_truth(config.truth_file);
        if (!truth.ok()) return truth.status();
        rows = as_open_possibilities(*truth);
        spdlog::info("oracle: allocating with the ground truth of {} ({} slots)", config.truth_file,
                     rows.size());
    } else {
        rows = p->env->list_open_possibilities();
    }
    for (const auto& row : rows) {
        if (auto st = p->table->load(row); !st.ok()) {
            spdlog::warn("open possibility row skipped: {}", std::string(st.message()));
        }
    }
    p->model = p->weights->get();
    auto predictor =
        make_shared_predictor(config, p->world.building, *p->measurements, p->clock->now());
    if (!predictor.ok()) return predictor.status();
    p->predictor = std::move(*predictor);
    const domain::OpenPossibilityLookup& lookup =
        p->predictor ? static_cast<const domain::OpenPossibilityLookup&>(*p->predictor) : *p->table;
    p->allocator = std::make_unique<allocator::Allocator>(p->world.building, *p->planner, lookup,
                                                          allocator_config(config));
    return absl::OkStatus();
}

/// The services over the stores, and the gRPC adapters over the services.
void start_services(Parts* p, const Config& config) {
    auto* parts = p;
    services::Dispatcher::Options dopt;
    const double lease_s = services::effective_lease_seconds(config.lease_seconds, *p->clock);
    if (lease_s > config.lease_seconds) {
        spdlog::info("lease {:.0f} simulated s ({:.0f} s wall at {}x)", lease_s,
                     services::kMinLeaseWallS, p->clock->speed());
    }
    dopt.lease = std::chrono::seconds(static_cast<long>(lease_s));
    dopt.snapshot_max_age = std::chrono::milliseconds(config.snapshot_max_age_ms);
    dopt.idle_retry_floor = std::chrono::seconds(static_cast<long>(std::ceil(
        p->clock->simulated_of_wall(domain::Seconds(config.idle_retry_floor_wall_s)).count())));
    p->dispatcher = std::make_unique<services::Dispatcher>(
        *p->tasks, *p->allocator, *p->planner, p->world.building, *p->clock,
        [parts] {
            std::lock_guard lock(parts->model_mu);
            return parts->model;
        },
        dopt, &p->plans);
    p->submission =
        std::make_unique<services::TaskSubmission>(*p->tasks, p->world, *p->planner, *p->clock);
    services::FleetRecorder::Options recorder_options;
    recorder_options.admission.max_ahead = std::chrono::seconds(config.measurement_max_future_s);
    recorder_options.admission.horizon = config.measurement_horizon;
    if (p->predictor) {
        recorder_options.on_stored = [parts](std::span<const domain::Measurement> stored) {
            parts->predictor->observe(stored);
        };
    }
    p->recorder = std::make_unique<services::FleetRecorder>(*p->measurements, *p->env, *p->table,
                                                            *p->clock, recorder_options);

    auto clock_info = [parts] { return parts->clock_info; };
    p->robot_sessions = std::make_unique<services::RobotSessions>(
        *p->dispatcher, *p->tasks, *p->recorder, *p->clock,
        services::RobotSessions::Options{lease_s, config.idle_retry_floor_wall_s});
    api::RobotLinkService::Options ropt;
    ropt.check_robot_id = [parts](const grpc::ServerContext& ctx, const std::string& robot_id) {
        return parts->guard->check_robot_id(ctx, robot_id);
    };
    p->robot_link =
        std::make_unique<api::RobotLinkService>(*p->robot_sessions, *p->recorder, clock_info, ropt);
    p->task_service = std::make_unique<api::TaskServiceImpl>(
        *p->submission, *p->tasks, *p->clock,
        [parts](const domain::RobotId& robot, std::vector<domain::TaskId> ids,
                const std::string& reason) { parts->robot_link->notify_cancel(robot, ids, reason); },
        [parts](std::size_t n) { parts->robot_link->nudge_idle(n); }, &p->plans);
    p->predictions = make_active_prediction_source(p->predictor.get(), *p->table, config.oracle);
    p->environment_service = std::make_unique<api::EnvironmentServiceImpl>(
        *p->env, *p->measurements, *p->recorder, p->world, *p->clock, clock_info, *p->predictions,
        config.expected_observation_hold_s);
    p->weights_service = std::make_unique<api::WeightsServiceImpl>(
        *p->weights, *p->clock, [parts](const domain::CostModel& m) {
            std::lock_guard lock(parts->model_mu);
            parts->model = m;
        });
    p->housekeeping = std::make_unique<services::Housekeeping>(
        *p->tasks, *p->recorder, *p->env, *p->clock, services::Housekeeping::Options{});
}

absl::Status start_grpc(Parts* p, const Config& config) {
    grpc::EnableDefaultHealthCheckService(true);
    grpc::reflection::InitProtoReflectionServerBuilderPlugin();
    grpc::ServerBuilder builder;
    builder.AddListeningPort(config.grpc_listen, p->grpc_credentials, &p->grpc_port);
    // Only the guarded wrappers are registered: every call passes the access policy.
    p->guarded_robot_link = std::make_unique<api::GuardedRobotLink>(*p->robot_link, *p->guard);
    p->guarded_tasks = std::make_unique<api::GuardedTaskService>(*p->task_service, *p->guard);
    p->guarded_environment =
        std::make_unique<api::GuardedEnvironmentService>(*p->environment_service, *p->guard);
    p->guarded_weights = std::make_unique<api::GuardedWeightsService>(*p->weights_service, *p->guard);
    builder.RegisterService(p->guarded_robot_link.get());
    builder.RegisterService(p->guarded_tasks.get());
    builder.RegisterService(p->guarded_environment.get());
    builder.RegisterService(p->guarded_weights.get());
    builder.SetMaxReceiveMessageSize(4 << 20);  // a larger message is refused (RESOURCE_EXHAUSTED)
    // Robots ping every 20 s (timeout 10 s) even without calls; accept pings every 10 s.
    builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10000);
    builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
    builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, 30000);
    builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 10000);
    p->grpc_server = builder.BuildAndStart();
    if (!p->grpc_server || p->grpc_port == 0) {
        return absl::UnavailableError(absl::StrCat(
            "cannot listen for gRPC on '", config.grpc_listen, "'",
            config.tls_cert.empty() ? "" : " (or the TLS certificate/key/CA cannot be used)"));
    }
    spdlog::info("gRPC listening on {} (port {}, {})", config.grpc_listen, p->grpc_port,
                 config.tls_cert.empty()          ? "plaintext"
                 : config.tls_client_ca.empty() ? "TLS"
                                                : "TLS, robot client certificates required");
    return absl::OkStatus();
}

/// The REST gateway, the dashboard and the operational routes (operational_routes.hpp).
absl::Status start_http(Parts* p, const Config& config) {
    if (config.http_listen.empty()) return absl::OkStatus();
    gateway::Gateway::Options gopt;
    gopt.forward_secret = p->gateway_secret;
    p->gateway = std::make_unique<gateway::Gateway>(
        p->grpc_server->InProcessChannel(grpc::ChannelArguments()), gopt);
    std::string static_dir = config.static_dir.empty() ? ROOMWISE_WEB_DIR : config.static_dir;
    if (!static_dir.empty() && !std::filesystem::exists(static_dir)) static_dir.clear();
    std::optional<gateway::HttpServer::Tls> http_tls;
    if (!config.tls_cert.empty()) http_tls = gateway::HttpServer::Tls{config.tls_cert, config.tls_key};
    p->http = std::make_unique<gateway::HttpServer>(*p->gateway, static_dir, http_tls);
    if (!p->http->valid()) {
        return absl::InvalidArgumentError(absl::StrCat(
            "HTTPS: cannot load the certificate '", config.tls_cert, "' or key '", config.tls_key, "'"));
    }
    auto* parts = p;
    p->dashboard = std::make_unique<DashboardFeed>(
        *p->env, *p->tasks, *p->clock, p->clock_info.speed(),
        [parts] { return parts->http->open_streams(); }, &p->plans);
    p->operational = std::make_unique<OperationalParts>(OperationalParts{
        [parts] { return parts->housekeeping->ready(); }, *p->robot_link, *p->recorder,
        *p->dispatcher, *p->tasks, p->metrics, *p->dashboard, *p->authorizer, *p->clock,
        config.truth_file});
    add_operational_routes(*p->http, *p->operational);
    auto [host, port] = split_host_port(config.http_listen);
    if (!p->http->start(host, port)) {
        return absl::UnavailableError(
            absl::StrCat("cannot listen for HTTP on '", config.http_listen, "'"));
    }
    spdlog::info("HTTP (REST, dashboard) listening on {}://{}:{}/",
                 config.tls_cert.empty() ? "http" : "https", host, p->http->port());
    return absl::OkStatus();
}

void log_access(const Parts* p, const Config& config) {
    if (p->authorizer->enabled()) {
        spdlog::info("auth is on: {} token(s){}; rate limit {} requests/s per client (burst {})",
                     p->token_store ? p->token_store->size() : 0,
                     config.tls_client_ca.empty() ? "" : ", robots by client certificate",
                     p->rate_per_s, config.rate_limit_burst);
    } else if (p->remote) {
        spdlog::warn("auth is off and insecure-allow-remote is set: anyone who reaches {} / {} "
                     "can use the whole API", config.grpc_listen, config.http_listen);
    } else {
        spdlog::warn("auth is off (no tokens-file, no tls-client-ca): listening on loopback only");
    }
}

/// Readiness (database reachable), expired leases, heartbeats, stale robots, and the dashboard
/// snapshot while someone watches: once a second.
void start_housekeeping(Parts* p) {
    auto* health = p->grpc_server->GetHealthCheckService();
    p->housekeeping_loop = std::make_unique<BackgroundLoop>(p->wall_clock, std::chrono::seconds(1), [p, health] {
        const bool ok = p->housekeeping->run_once();
        if (health != nullptr) health->SetServingStatus(ok);
        if (p->http && p->http->open_streams() > 0) p->dashboard->refresh();
    });
}

}  // namespace

absl::StatusOr<std::unique_ptr<ServerApp>> ServerApp::start(const Config& config) {
    auto p = std::make_unique<Parts>();
    p->config = config;
    configure_logging(config);
    for (auto step : {start_security, start_database, start_clock, load_world, start_learning}) {
        if (auto st = step(p.get(), config); !st.ok()) return st;
    }
    start_services(p.get(), config);
    if (auto st = start_grpc(p.get(), config); !st.ok()) return st;
    if (auto st = start_http(p.get(), config); !st.ok()) return st;
    log_access(p.get(), config);
    start_housekeeping(p.get());
    return std::unique_ptr<ServerApp>(new ServerApp(std::move(p)));
}

ServerApp::ServerApp(std::unique_ptr<Parts> parts) : parts_(std::move(parts)) {}

ServerApp::~ServerApp() { stop(); }

void ServerApp::stop() {
    if (!parts_ || parts_->stopping.exchange(true)) return;
    if (parts_->housekeeping_loop) parts_->housekeeping_loop->stop();
    if (parts_->http) parts_->http->stop();
    if (parts_->grpc_server) {
        parts_->grpc_server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
    }
    parts_->change_listener.reset();
    parts_->ingest_pool.reset();
    parts_->pool.reset();
    if (parts_->embedded) {
        if (auto st = parts_->embedded->stop(); !st.ok()) {
            spdlog::warn("stopping PostgreSQL: {}", std::string(st.message()));
        }
    }
}

int ServerApp::grpc_port() const { return parts_->grpc_port; }
int ServerApp::http_port() const { return parts_->http ? parts_->http->port() : 0; }

}  // namespace roomwise::app
