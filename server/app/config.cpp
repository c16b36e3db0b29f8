#include "app/config.hpp"

#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/time/time.h"
#include "prediction/predictor_factory.hpp"

namespace roomwise::app {
namespace {

using Setter = std::function<absl::Status(Config&, const std::string&)>;

struct Setting {
    std::string name;  ///< flag name without "--"; env ROOMWISE_<NAME upper, '-' -> '_'>; YAML key
    std::string help;
    Setter set;
};

absl::Status bad(const std::string& name, const std::string& value, const std::string& why) {
    return absl::InvalidArgumentError(
        absl::StrCat("setting '", name, "': invalid value '", value, "': ", why));
}

Setter string_setter(std::string Config::*field) {
    return [field](Config& c, const std::string& v) {
        c.*field = v;
        return absl::OkStatus();
    };
}

Setter bool_setter(const std::string& name, bool Config::*field) {
    return [=](Config& c, const std::string& v) {
        if (v != "true" && v != "false") return bad(name, v, "expected true or false");
        c.*field = v == "true";
        return absl::OkStatus();
    };
}

absl::StatusOr<double> parse_double(const std::string& name, const std::string& v, double min,
                                    double max) {
    double d = 0;
    const auto* end = v.data() + v.size();
    auto [ptr, ec] = std::from_chars(v.data(), end, d);
    if (ec != std::errc() || ptr != end || !std::isfinite(d)) return bad(name, v, "not a number");
    if (d < min || d > max) return bad(name, v, absl::StrCat("must be between ", min, " and ", max));
    return d;
}

Setter double_setter(const std::string& name, double Config::*field, double min, double max) {
    return [=](Config& c, const std::string& v) {
        auto d = parse_double(name, v, min, max);
        if (!d.ok()) return d.status();
        c.*field = *d;
        return absl::OkStatus();
    };
}

template <typename Int>
Setter int_setter(const std::string& name, Int Config::*field, long min, long max) {
    return [=](Config& c, const std::string& v) {
        long d = 0;
        const auto* end = v.data() + v.size();
        auto [ptr, ec] = std::from_chars(v.data(), end, d);
        if (ec != std::errc() || ptr != end) return bad(name, v, "not an integer");
        if (d < min || d > max) {
            return bad(name, v, absl::StrCat("must be between ", min, " and ", max));
        }
        c.*field = static_cast<Int>(d);
        return absl::OkStatus();
    };
}

std::vector<Setting> settings() {
    std::vector<Setting> s;
    s.push_back({"grpc-listen", "gRPC address host:port", string_setter(&Config::grpc_listen)});
    s.push_back({"http-listen", "REST/dashboard address host:port; empty disables",
                 string_setter(&Config::http_listen)});
    s.push_back({"database-url",
                 "PostgreSQL URL (postgresql://...); empty runs the embedded cluster",
                 string_setter(&Config::database_url)});
    s.push_back({"data-dir",
                 "folder of the embedded cluster and other state (default $XDG_DATA_HOME/roomwise, "
                 "else ~/.local/share/roomwise)",
                 string_setter(&Config::data_dir)});
    s.push_back({"embedded-pg-port", "port number of the embedded cluster's Unix socket",
                 int_setter("embedded-pg-port", &Config::embedded_pg_port, 1024, 65535)});
    s.push_back({"building", "building YAML (default: the shipped office)",
                 string_setter(&Config::building_path)});
    s.push_back({"migrations-dir", "folder of numbered SQL migrations",
                 string_setter(&Config::migrations_dir)});
    s.push_back({"static-dir", "folder of the dashboard's built files",
                 string_setter(&Config::static_dir)});
    s.push_back({"oracle", "true: allocate with the ground truth of --truth-file (evaluation only)",
                 [](Config& c, const std::string& v) {
                     if (v != "true" && v != "false") return bad("oracle", v, "expected true or false");
                     c.oracle = v == "true";
                     return absl::OkStatus();
                 }});
    s.push_back({"truth-file", "simulator ground-truth CSV served at /truth.json (dashboard)",
                 string_setter(&Config::truth_file)});
    s.push_back({"log-level", "trace|debug|info|warn|error", [](Config& c, const std::string& v) {
                     static const char* kLevels[] = {"trace", "debug", "info", "warn", "error"};
                     for (const char* l : kLevels) {
                         if (v == l) {
                             c.log_level = v;
                             return absl::OkStatus();
                         }
                     }
                     return bad("log-level", v, "expected trace, debug, info, warn or error");
                 }});
    s.push_back({"log-format", "text|json", [](Config& c, const std::string& v) {
                     if (v != "text" && v != "json") return bad("log-format", v, "expected text or json");
                     c.log_format = v;
                     return absl::OkStatus();
                 }});
    s.push_back({"sim-epoch", "simulated start time, RFC 3339 (e.g. 2026-12-14T08:00:00Z)",
                 [](Config& c, const std::string& v) {
                     absl::Time t;
                     std::string err;
                     if (!absl::ParseTime(absl::RFC3339_full, v, &t, &err)) {
                         return bad("sim-epoch", v, err);
                     }
                     c.sim_epoch = absl::ToChronoTime(t);
                     return absl::OkStatus();
                 }});
    s.push_back({"reset-sim-clock",
                 "true: start at --sim-epoch even when that turns the database's simulated clock back",
                 bool_setter("reset-sim-clock", &Config::reset_sim_clock)});
    s.push_back({"speed", "simulated seconds per wall second (1 = real time)",
                 double_setter("speed", &Config::speed, 0.001, 100000)});
    s.push_back({"slot-minutes", "open-possibility slot length in minutes (divides 1440)",
                 [](Config& c, const std::string& v) {
                     auto st = int_setter("slot-minutes", &Config::slot_minutes, 1, 1440)(c, v);
                     if (st.ok() && 1440 % c.slot_minutes != 0) {
                         return bad("slot-minutes", v, "must divide a day (1440 minutes)");
                     }
                     return st;
                 }});
    s.push_back({"prior-strength", "pseudo-count k of the open-possibility prior",
                 double_setter("prior-strength", &Config::prior_strength, 0, 1e6)});
    s.push_back({"predictor",
                 "what the allocator reads: table (the thesis's table), or a prediction model: " +
                     absl::StrJoin(prediction::predictor_names(), ", ") + " (default " +
                     std::string(kDefaultPredictor) + ", table with oracle; docs/prediction.md)",
                 [](Config& c, const std::string& v) {
                     const auto& names = prediction::predictor_names();
                     if (v != "table" && std::find(names.begin(), names.end(), v) == names.end()) {
                         return bad("predictor", v,
                                    "expected table or " + absl::StrJoin(names, ", "));
                     }
                     c.predictor = v;
                     return absl::OkStatus();
                 }});
    s.push_back({"predictor-history-days",
                 "a predictor other than table is rebuilt on start from this many days of "
                 "measurements before the clock (0 = all; default 56)",
                 int_setter("predictor-history-days", &Config::predictor_history_days, 0, 100000)});
    s.push_back({"dispatch-policy",
                 "how execute tasks are costed: expected (the default: expected robot seconds "
                 "with the doors' open windows) or thesis (eq. 3.2); docs/cost-model.md",
                 [](Config& c, const std::string& v) {
                     const auto p = allocator::dispatch_policy_from_string(v);
                     if (!p) return bad("dispatch-policy", v, "expected thesis or expected");
                     c.dispatch_policy = *p;
                     return absl::OkStatus();
                 }});
    s.push_back({"expected-min-attempt-p",
                 "expected policy: no trip whose chance of finding its doors open is below this "
                 "(0..1, default 0.1); it waits until the prediction reaches it",
                 double_setter("expected-min-attempt-p", &Config::expected_min_attempt_p, 0.0, 1.0)});
    s.push_back({"expected-idle-min-attempt-p",
                 "expected policy: a robot that would get no execute task (all deferred) tries "
                 "the best deferred one whose doors all have at least this chance now (0..1, "
                 "default 0.02; 0 = off); docs/cost-model.md",
                 double_setter("expected-idle-min-attempt-p", &Config::expected_idle_min_attempt_p,
                               0.0, 1.0)});
    s.push_back({"expected-floor-whole-chain",
                 "expected policy: the attempt floor also holds a chain back for the rooms of its "
                 "later goals (true) or only for its first goal's (false, the default: the goals "
                 "before a closed door are done anyway); docs/cost-model.md",
                 bool_setter("expected-floor-whole-chain", &Config::expected_floor_whole_chain)});
    s.push_back({"expected-marginal-rank",
                 "expected policy: rank a chain by what serving it now saves against starting it "
                 "a pass-over later (true, the default) or by its cost now less the pass-over's "
                 "delay value (false, the ninth session's rule); docs/cost-model.md",
                 bool_setter("expected-marginal-rank", &Config::expected_marginal_rank)});
    s.push_back({"expected-observation-hold-s",
                 "expected policy: a door's last measurement stands for this many simulated "
                 "seconds (0 ignores fresh measurements; default 300)",
                 double_setter("expected-observation-hold-s", &Config::expected_observation_hold_s,
                               0.0, 86400.0)});
    s.push_back({"expected-gather-release-value",
                 "expected policy: gather by value, what one task deferred behind a door is worth "
                 "to a gather trip there, times the door's open probability (0 = off, the "
                 "default; 1000 ranks such doors first); docs/cost-model.md",
                 double_setter("expected-gather-release-value",
                               &Config::expected_gather_release_value, 0.0, 1e9)});
    s.push_back({"fleet-assignment",
                 "expected policy: assign the requesting robot's best chains among it and the "
                 "robots soon free, so that it leaves a task another would reach while its door "
                 "is open (true or false, default false); docs/cost-model.md",
                 bool_setter("fleet-assignment", &Config::fleet_assignment)});
    s.push_back({"measurement-max-future-s",
                 "refuse measurements dated more than this many seconds after the server's clock",
                 int_setter("measurement-max-future-s", &Config::measurement_max_future_s, 0,
                            86400)});
    s.push_back({"measurement-horizon",
                 "refuse measurements dated before this time, RFC 3339 (default 2000-01-01T00:00:00Z)",
                 [](Config& c, const std::string& v) {
                     absl::Time t;
                     std::string err;
                     if (!absl::ParseTime(absl::RFC3339_full, v, &t, &err)) {
                         return bad("measurement-horizon", v, err);
                     }
                     c.measurement_horizon = absl::ToChronoTime(t);
                     return absl::OkStatus();
                 }});
    s.push_back({"lease-seconds", "simulated seconds a held task survives without progress",
                 double_setter("lease-seconds", &Config::lease_seconds, 1, 1e7)});
    s.push_back({"idle-retry-floor-wall-s",
                 "wall seconds an idle robot waits at least before asking again unless new work "
                 "wakes it (0: only the allocator's retry; at --speed 360 the default 2 is 12 "
                 "simulated minutes)",
                 double_setter("idle-retry-floor-wall-s", &Config::idle_retry_floor_wall_s, 0, 3600)});
    s.push_back({"db-pool-size", "database connections",
                 int_setter("db-pool-size", &Config::db_pool_size, 1, 256)});
    s.push_back({"db-ingest-pool-size",
                 "database connections of their own for measurement ingest and robot presence, "
                 "so task requests never wait behind them (0 = share the db-pool-size ones)",
                 int_setter("db-ingest-pool-size", &Config::db_ingest_pool_size, 0, 64)});
    s.push_back({"snapshot-max-age-ms",
                 "how old (wall ms) a task-request snapshot shared among robots may be for what "
                 "this server does not count (door possibilities, stations, other servers' "
                 "writes); 0 = one per request",
                 int_setter("snapshot-max-age-ms", &Config::snapshot_max_age_ms, 0, 60000)});
    s.push_back({"robot-radius", "robot radius, metres",
                 double_setter("robot-radius", &Config::robot_radius_m, 0.01, 5)});
    s.push_back({"robot-speed", "robot speed, m/s",
                 double_setter("robot-speed", &Config::robot_speed_mps, 0.01, 10)});
    s.push_back({"robot-turn-rate", "robot turn rate, rad/s",
                 double_setter("robot-turn-rate", &Config::robot_turn_rate_radps, 0.01, 20)});
    s.push_back({"battery-w-position", "battery percent per metre (eq. 3.1)",
                 double_setter("battery-w-position", &Config::battery_w_position, 0, 100)});
    s.push_back({"battery-w-angle", "battery percent per radian (eq. 3.1)",
                 double_setter("battery-w-angle", &Config::battery_w_angle, 0, 100)});
    s.push_back({"planner-seed", "seed of the planner's random sampling",
                 int_setter("planner-seed", &Config::planner_seed, 0, 4294967295L)});
    s.push_back({"tls-cert", "PEM certificate (chain) of the server: TLS on gRPC and HTTP",
                 string_setter(&Config::tls_cert)});
    s.push_back({"tls-key", "PEM private key of --tls-cert", string_setter(&Config::tls_key)});
    s.push_back({"tls-client-ca",
                 "PEM CA of robot client certificates: RobotLink needs one (mutual TLS)",
                 string_setter(&Config::tls_client_ca)});
    s.push_back({"tokens-file", "YAML file of bearer tokens (name, role, sha256); see docs/security.md",
                 string_setter(&Config::tokens_file)});
    s.push_back({"insecure-allow-remote",
                 "true: listen on non-loopback addresses although auth is off",
                 bool_setter("insecure-allow-remote", &Config::insecure_allow_remote)});
    s.push_back({"rate-limit",
                 "user API requests per second per client (0: no limit; default 50 with auth on, "
                 "none with auth off)",
                 [](Config& c, const std::string& v) {
                     auto d = parse_double("rate-limit", v, 0, 1e6);
                     if (!d.ok()) return d.status();
                     c.rate_limit_per_s = *d;
                     return absl::OkStatus();
                 }});
    s.push_back({"rate-burst", "user API requests a client may make at once",
                 double_setter("rate-burst", &Config::rate_limit_burst, 1, 1e6)});
    return s;
}

std::string env_name(const std::string& flag) {
    std::string out = "ROOMWISE_";
    for (char ch : flag) out += ch == '-' ? '_' : static_cast<char>(std::toupper(ch));
    return out;
}

}  // namespace

std::string usage() {
    std::ostringstream out;
    out << "usage: roomwise-server [--config FILE] [--SETTING VALUE ...]\n"
           "Each setting may also come from the environment (ROOMWISE_<SETTING>) or the YAML\n"
           "file (key SETTING); flags win over the environment, which wins over the file.\n\n";
    for (const auto& s : settings()) {
        out << "  --" << s.name << "  " << s.help << "  [" << env_name(s.name) << "]\n";
    }
    return out.str();
}

absl::StatusOr<Config> parse_config(int argc, const char* const* argv,
                                    const std::vector<std::string>& environment) {
    const auto table = settings();
    std::map<std::string, const Setting*> by_name;
    for (const auto& s : table) by_name[s.name] = &s;

    // The command line, parsed by CLI11 into strings; the settings' own setters validate every
    // layer's values alike below. Unknown flags and stray arguments are errors.
    CLI::App cli{"", "roomwise-server"};
    cli.set_help_flag();
    bool help = false;
    cli.add_flag("-h,--help", help);
    std::string config_file;
    cli.add_option("--config", config_file);
    std::map<std::string, std::string> given;
    for (const auto& s : table) cli.add_option("--" + s.name, given[s.name]);
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ExtrasError&) {
        return absl::InvalidArgumentError(absl::StrCat(
            "unknown flag or argument: ", absl::StrJoin(cli.remaining(), " "), " (see --help)"));
    } catch (const CLI::ParseError& e) {
        return absl::InvalidArgumentError(e.what());
    }
    if (help) return absl::NotFoundError(usage());
    std::map<std::string, std::string> from_flags;
    for (const auto& s : table) {
        if (cli.count("--" + s.name) > 0) from_flags[s.name] = given[s.name];
    }

    std::map<std::string, std::string> from_env;
    for (const auto& kv : environment) {
        auto eq = kv.find('=');
        if (eq == std::string::npos) continue;
        std::string key = kv.substr(0, eq);
        std::string value = kv.substr(eq + 1);
        if (key == "ROOMWISE_CONFIG" && config_file.empty()) config_file = value;
        for (const auto& s : table) {
            if (env_name(s.name) == key) from_env[s.name] = value;
        }
    }

    std::map<std::string, std::string> from_file;
    if (!config_file.empty()) {
        YAML::Node root;
        try {
            root = YAML::LoadFile(config_file);
        } catch (const YAML::Exception& e) {
            return absl::InvalidArgumentError(
                absl::StrCat("config file '", config_file, "': ", e.what()));
        }
        if (root && !root.IsNull()) {
            if (!root.IsMap()) {
                return absl::InvalidArgumentError(
                    absl::StrCat("config file '", config_file, "': expected a mapping of settings"));
            }
            for (const auto& kv : root) {
                const auto key = kv.first.as<std::string>();
                if (!by_name.contains(key)) {
                    return absl::InvalidArgumentError(absl::StrCat(
                        "config file '", config_file, "': unknown setting '", key, "'"));
                }
                if (!kv.second.IsScalar()) {
                    return absl::InvalidArgumentError(absl::StrCat(
                        "config file '", config_file, "': setting '", key, "' must be a scalar"));
                }
                from_file[key] = kv.second.Scalar();
            }
        }
    }

    Config config;
    for (const auto* source : {&from_file, &from_env, &from_flags}) {
        for (const auto& [name, value] : *source) {
            if (auto st = by_name.at(name)->set(config, value); !st.ok()) return st;
        }
    }
    if (config.data_dir.empty()) {
        // Not relative to where the command was typed (issue 14: "var" in another folder was a
        // fresh, empty database): the XDG data folder of the user.
        std::string xdg, home;
        for (const auto& kv : environment) {
            if (kv.rfind("XDG_DATA_HOME=", 0) == 0) xdg = kv.substr(14);
            if (kv.rfind("HOME=", 0) == 0) home = kv.substr(5);
        }
        if (!xdg.empty() && xdg.front() == '/') {
            config.data_dir = xdg + "/roomwise";
        } else if (!home.empty()) {
            config.data_dir = home + "/.local/share/roomwise";
        } else {
            config.data_dir = "/var/lib/roomwise";  // a service without a home
        }
    }
    if (config.tls_cert.empty() != config.tls_key.empty()) {
        return absl::InvalidArgumentError(
            "settings 'tls-cert' and 'tls-key' go together: give both or neither");
    }
    if (!config.tls_client_ca.empty() && config.tls_cert.empty()) {
        return absl::InvalidArgumentError(absl::StrCat(
            "setting 'tls-client-ca' ('", config.tls_client_ca,
            "') needs TLS: give 'tls-cert' and 'tls-key' too"));
    }
    return config;
}

}  // namespace roomwise::app
