#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "allocator/allocator.hpp"
#include "allocator/expected_cost.hpp"
#include "domain/open_possibility_learning.hpp"
#include "domain/time.hpp"

namespace roomwise::app {

/// The server's configuration, parsed and validated once at start (flags > environment > file).
struct Config {
    std::string grpc_listen = "127.0.0.1:50051";
    std::string http_listen = "127.0.0.1:8080";
    /// Empty: run the embedded PostgreSQL cluster under `data_dir`.
    std::string database_url;
    /// Folder of the embedded cluster; parse_config fills in the user's XDG data folder
    /// when none is given (never a path relative to the working directory).
    std::string data_dir;
    int embedded_pg_port = 54329;
    std::string building_path;  ///< building YAML; default: the shipped office
    std::string migrations_dir;  ///< default: the source tree's migrations/
    std::string static_dir;      ///< dashboard files; default: the build's web/ output
    /// The simulator's ground-truth CSV (roomwise-sim --truth-out), served as /truth.json for the
    /// dashboard; empty: no ground truth (404).
    std::string truth_file;
    /// Evaluation upper bound: the allocator uses the ground truth of `truth_file` instead of the
    /// learned open possibilities (which are still learned and stored).
    bool oracle = false;
    std::string log_level = "info";
    std::string log_format = "text";  ///< "text" or "json"

    /// Simulated clock: when `speed` != 1 or `sim_epoch` is set, time runs from `sim_epoch` at
    /// `speed` simulated seconds per wall second.
    std::optional<domain::Timestamp> sim_epoch;
    /// Start at `sim_epoch` even if that turns a stored simulated clock back (logged).
    bool reset_sim_clock = false;
    double speed = 1.0;

    int slot_minutes = 60;          ///< open-possibility slot length
    double prior_strength = 4.0;    ///< pseudo-count k of the learning formula
    /// What the allocator reads: "table" (the thesis's table from the database), or a model of
    /// server/prediction (docs/prediction.md: auto, slot, pooled, periodic, persistence,
    /// constant), rebuilt from the stored measurements on start. Unset: effective_predictor.
    std::optional<std::string> predictor;
    /// A predictor other than the table is rebuilt on start from the measurements of this many
    /// days before the server's clock (0: all of them). 56 days are four of the pooled model's
    /// 14-day half-lives: older measurements weigh less than 1/16 of the latest.
    int predictor_history_days = 56;
    /// How the allocator costs execute tasks: expected (the default: expected robot seconds
    /// with open windows, docs/cost-model.md "The expected policy") or thesis (eq. 3.2).
    allocator::DispatchPolicy dispatch_policy = allocator::DispatchPolicy::kExpected;
    /// The expected policy's attempt floor and observation hold (allocator::ExpectedCostConfig
    /// min_attempt_p and OutlookConfig::observation_hold_s; docs/cost-model.md).
    double expected_min_attempt_p = allocator::ExpectedCostConfig{}.min_attempt_p;
    double expected_observation_hold_s = allocator::OutlookConfig{}.observation_hold_s;
    /// The expected policy's floor over a chain (ExpectedCostConfig::floor_whole_chain).
    bool expected_floor_whole_chain = allocator::ExpectedCostConfig{}.floor_whole_chain;
    /// The expected policy's rank (ExpectedCostConfig::marginal_rank).
    bool expected_marginal_rank = allocator::ExpectedCostConfig{}.marginal_rank;
    /// The expected policy's idle attempts (ExpectedCostConfig::idle_min_attempt_p; 0 off).
    double expected_idle_min_attempt_p = allocator::ExpectedCostConfig{}.idle_min_attempt_p;
    /// The expected policy's gather by value (ExpectedCostConfig::gather_release_value; 0 off).
    double expected_gather_release_value = allocator::ExpectedCostConfig{}.gather_release_value;
    /// The expected policy's fleet-level assignment (allocator::FleetAssignmentConfig, off by
    /// default: docs/evaluation.md, "Fleet-level assignment").
    bool fleet_assignment = allocator::FleetAssignmentConfig{}.enabled;
    /// Clock sanity of measurements (services::MeasurementClockPolicy): refused when dated
    /// more than this after the server's clock, or before `measurement_horizon`.
    int measurement_max_future_s = 300;
    domain::Timestamp measurement_horizon =
        std::chrono::sys_days{std::chrono::year{2000} / std::chrono::January / 1};
    double lease_seconds = 120.0;   ///< simulated seconds a held task survives without progress
    /// An idle robot's NoTask retry is at least this much wall time (0: the allocator's own
    /// retry, in simulated seconds, only); see services::RobotSessions::Options.
    double idle_retry_floor_wall_s = 2.0;
    int db_pool_size = 8;
    /// Connections of their own for measurement ingest and robot presence (a second pool), so a
    /// robot's task request never waits behind them for a connection; 0 shares db_pool_size's.
    int db_ingest_pool_size = 2;
    int snapshot_max_age_ms = 100;  ///< Dispatcher::Options::snapshot_max_age

    // The server's model of a robot (its estimate, which may differ from the robots' truth).
    double robot_radius_m = 0.25;
    double robot_speed_mps = 0.5;
    double robot_turn_rate_radps = 1.0;
    double battery_w_position = 0.05;  ///< percent per metre
    double battery_w_angle = 0.02;     ///< percent per radian
    unsigned planner_seed = 42;

    // Security (docs/security.md). Files are PEM; all empty: no TLS.
    std::string tls_cert;       ///< server certificate (chain) for gRPC and HTTP
    std::string tls_key;        ///< its private key
    std::string tls_client_ca;  ///< CA of robot client certificates: mutual TLS for RobotLink
    std::string tokens_file;    ///< bearer tokens (YAML); empty: no tokens
    /// Without tokens and client CA (auth off) the server refuses non-loopback addresses
    /// unless this is set.
    bool insecure_allow_remote = false;
    /// User API requests per second per client; 0: none. Unset: 50 with auth on, none with
    /// auth off (loopback only, where every local client shares one address).
    std::optional<double> rate_limit_per_s;
    double rate_limit_burst = 100.0;
};

/// The allocator's settings from `config` (its dispatch policy and the expected policy's floor
/// and hold; the rest default).
/// (Inline: roomwise-whatif builds the server's allocator from a Config without the app library.)
[[nodiscard]] inline allocator::AllocatorConfig allocator_config(const Config& config) {
    allocator::AllocatorConfig out;
    out.policy = config.dispatch_policy;
    out.expected.min_attempt_p = config.expected_min_attempt_p;
    out.expected.idle_min_attempt_p = config.expected_idle_min_attempt_p;
    out.expected.marginal_rank = config.expected_marginal_rank;
    out.expected.floor_whole_chain = config.expected_floor_whole_chain;
    out.expected.outlook.observation_hold_s = config.expected_observation_hold_s;
    out.expected.fleet.enabled = config.fleet_assignment;
    out.expected.gather_release_value = config.expected_gather_release_value;
    return out;
}

/// How the open possibilities are learned (slot-minutes, prior-strength): the one value the
/// measurement store, the allocator's table and roomwise-whatif's stores are all given.
/// (Inline for roomwise-whatif, as allocator_config.)
[[nodiscard]] inline domain::PossibilityLearning possibility_learning(const Config& config) {
    return {std::chrono::minutes(config.slot_minutes), config.prior_strength};
}

/// The predictor without --predictor (docs/prediction.md, "The default").
inline constexpr std::string_view kDefaultPredictor = "auto";

/// The predictor the allocator reads: --predictor when given; otherwise kDefaultPredictor, or
/// "table" when `oracle` (the oracle allocates with the ground truth through the table).
/// (Inline: the what-if engine uses the server's Config without its parser.)
[[nodiscard]] inline std::string effective_predictor(const Config& config, bool oracle) {
    if (config.predictor) return *config.predictor;
    return oracle ? std::string("table") : std::string(kDefaultPredictor);
}

/// Parses argv, then the environment (ROOMWISE_<NAME>), then the YAML file given by --config or
/// ROOMWISE_CONFIG. Errors name the setting and the value. `--help` yields a NotFound status
/// whose message is the usage text.
absl::StatusOr<Config> parse_config(int argc, const char* const* argv,
                                    const std::vector<std::string>& environment);

/// The usage text listing every setting.
std::string usage();

}  // namespace roomwise::app
