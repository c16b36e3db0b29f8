// roomwise-whatif: the fast engine of the evaluation (docs/evaluation.md, "Fast engine").
// Runs strategies x seeds x days of a fleet with the production decision code on a virtual
// clock, in one process, and writes the results documents roomwise-eval writes
// (OUT/results/<strategy>-s<seed>.json, OUT/timings.tsv), which tools/roomwise_eval_report.py
// reads. With --robots A..B it sizes the fleet instead: one run per fleet size, a table of
// throughput and completion time against the number of robots.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/flags.hpp"
#include "simulator/door_schedule.hpp"
#include "spdlog/spdlog.h"
#include "whatif/fleet_simulation.hpp"
#include "whatif/scenario.hpp"
#include "whatif/strategy.hpp"
#include "whatif/tuner.hpp"
#include "world/world.hpp"

namespace {

using namespace roomwise;
using nlohmann::json;

struct Flags {
    std::string building = "simulator/worlds/office/building.yaml";
    std::string schedule;  // default: door_schedule.yaml next to the building
    std::string strategies = "aware,blind,nearest,oracle";
    std::string sweep;
    std::string seeds = "1";
    std::string robots = "10";  // N, or A..B for fleet sizing
    int days = 1;
    bool same_weekday = false;
    double day_hours = 10;
    double rate = 60;
    double chain_fraction = 0.2;
    double deadline_fraction = 0;  // share of submissions with a deadline (issue 18)
    double deadline_min = 30;      // minutes from arrival to deadline
    double speed = 300;
    double idle_retry_sim_s = 60;
    int answer_delay_ticks = 1;
    std::string predictor;  ///< empty: the server's default (app::effective_predictor)
    std::string dispatch_policy = "expected";
    double min_attempt_p = app::Config{}.expected_min_attempt_p;
    double observation_hold_s = app::Config{}.expected_observation_hold_s;
    double idle_min_attempt_p = app::Config{}.expected_idle_min_attempt_p;
    bool marginal_rank = app::Config{}.expected_marginal_rank;
    bool floor_whole_chain = app::Config{}.expected_floor_whole_chain;
    bool fleet_assignment = app::Config{}.fleet_assignment;
    double gather_release_value = app::Config{}.expected_gather_release_value;
    std::string first_monday = "2027-01-04";
    std::string out = "var/whatif";
    std::string log_level = "warn";
    bool trace = false;
    int jobs = 1;
    std::string remove_stations;  // comma-separated station ids ("what happens if")
    std::string tune;             // name=v1,v2;name=... (whatif/tuner.hpp)
    int tune_rounds = 3;
    double tune_failed_trip_min = whatif::TuneObjective{}.failed_trip_min;
    double tune_max_completed_loss = whatif::TuneObjective{}.max_completed_loss;
    std::vector<int> stations_removed;  // parsed from remove_stations
};

std::vector<std::string> split(const std::string& v) {
    std::vector<std::string> out;
    std::stringstream list(v);
    for (std::string item; std::getline(list, item, ',');) {
        if (!item.empty()) out.push_back(item);
    }
    return out;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) return {};
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Morning (08:00 UTC) of the d-th working day from `monday` (with same_weekday: of the d-th
/// Monday), as roomwise-eval's day_epoch.
double unix_seconds(domain::Timestamp t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
}

domain::Timestamp day_start(std::chrono::sys_days monday, int d, bool same_weekday) {
    const int offset = same_weekday ? (d - 1) * 7 : (d - 1) / 5 * 7 + (d - 1) % 5;
    return domain::Timestamp(monday + std::chrono::days(offset) + std::chrono::hours(8));
}

/// The weights as GetWeights answers them in proto JSON (v1.Weights: camelCase names, zero
/// values left out), the form the real mode's results documents hold.
json weights_json(const domain::CostModel& m) {
    const auto put = [](json& o, const char* name, double v) {
        if (v != 0.0) o[name] = v;
    };
    json e = json::object(), d = json::object(), s = json::object(), t = json::object();
    put(e, "battery", m.execute.battery);
    put(e, "waiting", m.execute.waiting);
    put(e, "possibility", m.execute.possibility);
    put(e, "priority", m.execute.priority);
    put(e, "threshold", m.execute.threshold);
    put(d, "battery", m.door.battery);
    put(d, "time", m.door.time);
    put(d, "possibility", m.door.possibility);
    put(d, "isUsed", m.door.is_used);
    put(s, "battery", m.station.battery);
    put(s, "time", m.station.time);
    put(t, "chargingBattery", m.thresholds.charging_battery_pct);
    put(t, "reserveBattery", m.thresholds.reserve_battery_pct);
    put(t, "chargeTarget", m.thresholds.charge_target_pct);
    if (m.thresholds.gather_enabled) t["gatherEnabled"] = true;
    return {{"execute", e}, {"door", d}, {"station", s}, {"thresholds", t}};
}

/// One CSV row of the attempt trace (--trace): `door` is the door the attempt failed at or,
/// for a success, the last goal's door (0: none).
void write_attempt(std::ostream& out, const whatif::AttemptRecord& a) {
    const auto& o = a.outcome;
    const std::size_t at = static_cast<std::size_t>(std::max(0, o.goals_reached));
    int door = 0;
    if (!o.succeeded && at < a.goal_doors.size()) {
        door = a.goal_doors[at];
    } else if (o.succeeded && !a.goal_doors.empty()) {
        door = a.goal_doors.back();
    }
    std::string tasks;
    for (const auto id : o.task_ids) absl::StrAppend(&tasks, tasks.empty() ? "" : ";", id);
    std::string description = o.description;
    std::replace(description.begin(), description.end(), ',', ';');
    out << absl::StrFormat("%.1f,%.1f,%s,%s,%d,%d,%d,%d,%s,%s,%s,%s\n", unix_seconds(a.dispatched),
                           unix_seconds(a.finished), a.robot, agent::to_string(o.kind),
                           o.succeeded ? 1 : 0, a.goal_doors.size(), o.goals_reached, door, tasks,
                           description,
                           a.door_seen_open ? (*a.door_seen_open ? "1" : "0") : "",
                           a.door_seen_open ? absl::StrFormat("%.0f", a.door_seen_age_s) : "");
}

struct RunResult {
    json document;
    double wall_s = 0;
};

RunResult run_one(const world::World& world, const sim::DoorSchedule& schedule,
                  whatif::FleetOptions options, const Flags& f, std::chrono::sys_days monday,
                  std::vector<double>* wall_per_day, const std::filesystem::path& trace_path) {
    const auto started = std::chrono::steady_clock::now();
    auto sim = whatif::FleetSimulation::create(world, schedule, options);
    if (!sim.ok()) throw std::runtime_error(std::string(sim.status().message()));
    std::ofstream trace;
    if (!trace_path.empty()) {
        trace.open(trace_path);
        trace << "dispatched_s,finished_s,robot,kind,succeeded,goals,goals_reached,door,tasks,description,seen_open,seen_age_s\n";
        (*sim)->on_attempt([&trace](const whatif::AttemptRecord& a) { write_attempt(trace, a); });
    }
    const auto truth = (*sim)->truth();
    eval::RunInfo run;
    run.strategy = options.strategy;
    run.seed = options.seed;
    run.building = f.building;
    run.mode = "fast";
    run.predictor = app::effective_predictor(options.server, whatif::is_oracle(options.strategy));
    run.dispatch_policy = std::string(allocator::to_string(options.server.dispatch_policy));
    if (options.server.dispatch_policy == allocator::DispatchPolicy::kExpected) {
        run.policy_settings = {{"min_attempt_p", options.server.expected_min_attempt_p},
                               {"observation_hold_s", options.server.expected_observation_hold_s},
                               {"idle_min_attempt_p", options.server.expected_idle_min_attempt_p},
                               {"marginal_rank", options.server.expected_marginal_rank ? 1.0 : 0.0},
                               {"floor_whole_chain", options.server.expected_floor_whole_chain ? 1.0 : 0.0},
                               {"fleet_assignment", options.server.fleet_assignment ? 1.0 : 0.0},
                               {"gather_release_value", options.server.expected_gather_release_value}};
    }
    run.robots = options.robots;
    run.hours = f.days * f.day_hours;
    run.days = f.days;
    run.day_hours = f.day_hours;
    for (int d = 1; d <= f.days; ++d) {
        const auto day_from = std::chrono::steady_clock::now();
        const auto start = day_start(monday, d, f.same_weekday);
        run.day_starts.push_back(
            static_cast<double>(std::chrono::duration_cast<std::chrono::seconds>(start.time_since_epoch()).count()));
        (*sim)->run_day(d, start);
        run.learning_curve.push_back(eval::learning_metrics(truth, (*sim)->possibility_slots(), d));
        if (wall_per_day) {
            wall_per_day->push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - day_from).count());
        }
    }
    RunResult r;
    auto metrics = eval::run_metrics((*sim)->task_records(), run);
    const auto& audit = (*sim)->floor_audit();
    metrics["attempt_floor_audit"] = {{"floor", audit.floor},
                                      {"goals", audit.goals},
                                      {"goals_no_door", audit.no_door},
                                      {"goals_inside_room", audit.inside_room},
                                      {"below_seen_open", audit.below_seen_open},
                                      {"below_deadline", audit.below_deadline},
                                      {"below_idle_attempt", audit.below_idle_attempt},
                                      {"below_later_goal", audit.below_later_goal},
                                      {"below_unexplained", audit.below_unexplained}};
    r.document = eval::run_document(run, weights_json((*sim)->model()), std::move(metrics));
    if (!f.stations_removed.empty()) r.document["stations_removed"] = f.stations_removed;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return r;
}


/// One run of the engine: its options, where its document goes, and what it gave.
struct Run {
    whatif::FleetOptions options;
    std::string name;
    std::filesystem::path result_path, days_path;
    std::chrono::steady_clock::time_point started;
    double wall_s = 0;
    json document;
    std::vector<double> wall_per_day;
};

/// The options of one run from the flags (the server's settings as roomwise-server's flags).
whatif::FleetOptions run_options(const Flags& f, allocator::DispatchPolicy policy,
                                 const std::string& strategy, int seed, int robots) {
    whatif::FleetOptions o;
    o.robots = robots;
    o.day_hours = f.day_hours;
    o.rate_per_hour = f.rate;
    o.chain_fraction = f.chain_fraction;
    o.deadline_fraction = f.deadline_fraction;
    o.deadline_min = f.deadline_min;
    o.seed = seed;
    o.strategy = strategy;
    o.speed = f.speed;
    o.idle_retry_floor_s = f.idle_retry_sim_s;
    o.answer_delay_ticks = f.answer_delay_ticks;
    if (!f.predictor.empty()) o.server.predictor = f.predictor;
    o.server.dispatch_policy = policy;
    o.server.expected_min_attempt_p = f.min_attempt_p;
    o.server.expected_observation_hold_s = f.observation_hold_s;
    o.server.expected_idle_min_attempt_p = f.idle_min_attempt_p;
    o.server.expected_marginal_rank = f.marginal_rank;
    o.server.expected_floor_whole_chain = f.floor_whole_chain;
    o.server.fleet_assignment = f.fleet_assignment;
    o.server.expected_gather_release_value = f.gather_release_value;
    return o;
}

Run make_run(const Flags& f, whatif::FleetOptions options, std::string name) {
    Run r;
    r.options = std::move(options);
    r.name = std::move(name);
    r.result_path = std::filesystem::path(f.out) / "results" / (r.name + ".json");
    r.days_path = std::filesystem::path(f.out) / "work" / (r.name + ".days");
    return r;
}

/// Runs `runs`, up to --jobs at once, every run in a fresh process, as roomwise-eval runs the
/// real fleet: the planner's trajectory smoothing draws from OMPL's process-wide random
/// sequence, so a run in a process that planned before would depend on the runs before it
/// (docs/planner.md, "Determinism"). Each run is deterministic, so the results do not depend
/// on how many run side by side (whatif_test checks the documents are identical). Prints a
/// line per finished run with an estimate of the time left; throws if a run fails.
void execute(std::vector<Run>& runs, const Flags& f, const world::World& world,
             const sim::DoorSchedule& schedule, std::chrono::sys_days monday) {
    const std::size_t total = runs.size();
    std::size_t done = 0, next = 0;
    std::map<pid_t, std::size_t> running;  // child -> index into runs
    const auto all_from = std::chrono::steady_clock::now();
    const auto start_run = [&](std::size_t i) {
        Run& r = runs[i];
        r.started = std::chrono::steady_clock::now();
        std::cout.flush();  // the child must not inherit (and repeat) our output
        const pid_t child = fork();
        if (child < 0) throw std::runtime_error("fork failed");
        if (child == 0) {
            int code = 0;
            try {
                std::vector<double> walls;
                const auto res = run_one(
                    world, schedule, r.options, f, monday, &walls,
                    f.trace ? std::filesystem::path(f.out) / "attempts" / (r.name + ".csv")
                            : std::filesystem::path());
                std::ofstream(r.result_path) << res.document.dump(2) << "\n";
                std::ofstream days_out(r.days_path);
                for (double w : walls) days_out << w << "\n";
            } catch (const std::exception& e) {
                std::cerr << "roomwise-whatif: " << r.name << ": " << e.what() << "\n";
                code = 1;
            }
            _exit(code);  // no destructors: the parent's streams are not ours
        }
        running.emplace(child, i);
    };
    while (done < total) {
        while (running.size() < static_cast<std::size_t>(f.jobs) && next < total) start_run(next++);
        int status = 0;
        const pid_t child = waitpid(-1, &status, 0);
        const auto it = running.find(child);
        if (it == running.end()) continue;
        Run& r = runs[it->second];
        running.erase(it);
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
            for (const auto& [pid, idx] : running) kill(pid, SIGTERM);
            throw std::runtime_error("run " + r.name + " failed");
        }
        r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.started).count();
        {
            std::ifstream in(r.result_path);
            r.document = json::parse(in);
        }
        {
            std::ifstream in(r.days_path);
            for (double w; in >> w;) r.wall_per_day.push_back(w);
        }
        const auto& mx = r.document["metrics"];
        ++done;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - all_from).count();
        std::cout << absl::StrFormat(
            "roomwise-whatif: run %d/%d done (%s seed %d, %d robots): %d of %d execute tasks completed, first attempt %.3f, %.1f s wall; elapsed %.0f s, about %.0f s left\n",
            done, total, r.options.strategy, r.options.seed, r.options.robots,
            mx["execute_completed"].get<long>(), mx["execute_submitted"].get<long>(),
            mx["first_attempt_success"].get<double>(), r.wall_s, elapsed,
            elapsed / done * (total - done));
        std::cout.flush();
    }
}

/// A metric of a results document as a number (NaN when absent or null).
double metric(const json& document, const char* key) {
    const auto& m = document["metrics"];
    return m.contains(key) && m[key].is_number() ? m[key].get<double>() : std::nan("");
}

/// --tune: the coordinate search of whatif/tuner.hpp over the given settings, each candidate
/// run with every seed; prints the ranked table and writes OUT/tune.tsv.
int tune(const Flags& f, const std::vector<whatif::TuneParameter>& parameters,
         allocator::DispatchPolicy policy, const std::string& strategy,
         const std::vector<int>& seeds, int robots, const world::World& world,
         const sim::DoorSchedule& schedule, std::chrono::sys_days monday) {
    const whatif::TuneObjective objective{f.tune_failed_trip_min, f.tune_max_completed_loss};
    const whatif::FleetOptions base = run_options(f, policy, strategy, seeds.front(), robots);
    whatif::CoordinateSearch::Point start;
    for (const auto& p : parameters) start.push_back(whatif::tune_value(base, p.name));
    whatif::CoordinateSearch search(parameters, start, f.tune_rounds);
    struct Candidate {
        int index = 0;
        whatif::CoordinateSearch::Point point;
        whatif::TuneOutcome mean;
        double failed_sd = 0, completion_sd = 0;
        double score = 0;    ///< what the search minimises (tune_score)
        double minutes = 0;  ///< the objective shown (tune_minutes)
        bool feasible = true;
    };
    std::vector<Candidate> candidates;
    std::optional<whatif::TuneOutcome> baseline;
    const auto settings_of = [&](const whatif::CoordinateSearch::Point& p) {
        std::string out;
        for (std::size_t i = 0; i < p.size(); ++i) {
            absl::StrAppend(&out, out.empty() ? "" : " ", search.parameters()[i].name, "=",
                            absl::StrFormat("%g", p[i]));
        }
        return out;
    };
    std::cout << absl::StrFormat(
        "roomwise-whatif --tune: %s, %d seed(s), %d robots; score = completion mean (min) + %g x failed trips per completed, completed >= %.1f %% of the start point's; at most %d round(s)\n",
        strategy, seeds.size(), robots, objective.failed_trip_min,
        100.0 * (1.0 - objective.max_completed_loss), f.tune_rounds);
    for (auto batch = search.next_batch(); !batch.empty(); batch = search.next_batch()) {
        std::vector<Run> runs;
        for (std::size_t b = 0; b < batch.size(); ++b) {
            const int index = static_cast<int>(candidates.size() + b);
            for (int seed : seeds) {
                auto o = run_options(f, policy, strategy, seed, robots);
                for (std::size_t i = 0; i < parameters.size(); ++i) {
                    whatif::set_tune_value(o, search.parameters()[i].name, batch[b][i]);
                }
                runs.push_back(make_run(f, std::move(o), absl::StrFormat("tune-%d-s%d", index, seed)));
            }
        }
        execute(runs, f, world, schedule, monday);
        for (std::size_t b = 0; b < batch.size(); ++b) {
            Candidate c;
            c.index = static_cast<int>(candidates.size());
            c.point = batch[b];
            std::vector<double> failed, completion;
            const double n = static_cast<double>(seeds.size());
            for (std::size_t k = 0; k < seeds.size(); ++k) {
                Run& r = runs[b * seeds.size() + k];
                // The document names the candidate and its settings (the report reads both).
                r.document["strategy"] = absl::StrFormat("tune-%d", c.index);
                for (std::size_t i = 0; i < parameters.size(); ++i) {
                    r.document["tune_settings"][search.parameters()[i].name] = c.point[i];
                }
                std::ofstream(r.result_path) << r.document.dump(2) << "\n";
                c.mean.completed += metric(r.document, "execute_completed") / n;
                c.mean.failed_trips_per_completed += metric(r.document, "failed_trips_per_completed") / n;
                c.mean.completion_mean_min += metric(r.document, "completion_mean_s") / 60.0 / n;
                c.mean.completion_p95_min += metric(r.document, "completion_p95_s") / 60.0 / n;
                c.mean.energy_per_completed_pct += metric(r.document, "energy_per_completed_pct") / n;
                failed.push_back(metric(r.document, "failed_trips_per_completed"));
                completion.push_back(metric(r.document, "completion_mean_s") / 60.0);
            }
            const auto sd = [](const std::vector<double>& v) {
                if (v.size() < 2) return 0.0;
                double m = 0, ss = 0;
                for (double x : v) m += x / static_cast<double>(v.size());
                for (double x : v) ss += (x - m) * (x - m);
                return std::sqrt(ss / static_cast<double>(v.size() - 1));
            };
            c.failed_sd = sd(failed);
            c.completion_sd = sd(completion);
            if (!baseline) baseline = c.mean;
            c.score = whatif::tune_score(c.mean, *baseline, objective);
            c.minutes = whatif::tune_minutes(c.mean, objective);
            c.feasible = whatif::tune_feasible(c.mean, *baseline, objective);
            search.report(c.point, c.score);
            std::cout << absl::StrFormat(
                "roomwise-whatif --tune: candidate %d (%s): failed trips per completed %.3f, completion mean %.1f min, completed %.0f, score %.2f%s\n",
                c.index, settings_of(c.point), c.mean.failed_trips_per_completed,
                c.mean.completion_mean_min, c.mean.completed,
                c.minutes, c.feasible ? "" : " (loses tasks)");
            candidates.push_back(std::move(c));
        }
    }
    std::vector<const Candidate*> ranked;
    for (const auto& c : candidates) ranked.push_back(&c);
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const Candidate* a, const Candidate* b) { return a->score < b->score; });
    std::ofstream tsv(std::filesystem::path(f.out) / "tune.tsv");
    tsv << "rank\tcandidate";
    for (const auto& p : search.parameters()) tsv << '\t' << p.name;
    tsv << "\tcompleted\tfailed_trips_per_completed\tfailed_trips_sd\tcompletion_mean_min\tcompletion_mean_sd\tcompletion_p95_min\tenergy_per_completed_pct\tkeeps_completed\tscore\n";
    std::cout << absl::StrFormat("\nTuned (%s/tune.tsv; %d candidates, %d round(s); best first; ± is the standard deviation over the seeds, not an interval)\n\n",
                                 f.out, candidates.size(), search.rounds());
    std::cout << "| rank | candidate | settings | completed | failed trips per completed | completion mean (min) | completion p95 (min) | energy per completed (%) | score |\n|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < ranked.size(); ++k) {
        const Candidate& c = *ranked[k];
        const bool feasible = c.feasible;
        const bool is_start = c.index == 0;
        tsv << k + 1 << '\t' << c.index;
        for (double v : c.point) tsv << '\t' << v;
        tsv << absl::StrFormat("\t%.1f\t%.4f\t%.4f\t%.2f\t%.2f\t%.2f\t%.3f\t%d\t%.3f\n", c.mean.completed,
                               c.mean.failed_trips_per_completed, c.failed_sd,
                               c.mean.completion_mean_min, c.completion_sd,
                               c.mean.completion_p95_min, c.mean.energy_per_completed_pct,
                               feasible ? 1 : 0, c.minutes);
        // One seed has no spread to show.
        const bool spread = seeds.size() > 1;
        std::cout << absl::StrFormat(
            "| %d | %d%s | %s | %.0f%s | %.3f%s | %.1f%s | %.1f | %.2f | %.2f |\n", k + 1, c.index,
            is_start ? " (start)" : "", settings_of(c.point), c.mean.completed,
            feasible ? "" : " (loses tasks)", c.mean.failed_trips_per_completed,
            spread ? absl::StrFormat(" ± %.3f", c.failed_sd) : "", c.mean.completion_mean_min,
            spread ? absl::StrFormat(" ± %.1f", c.completion_sd) : "", c.mean.completion_p95_min,
            c.mean.energy_per_completed_pct, c.minutes);
    }
    std::cout << "\nbest: " << settings_of(search.best())
              << " (as server flags: --expected-min-attempt-p, --expected-observation-hold-s; weights via SetWeights)\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Flags f;
    common::FlagParser parser("roomwise-whatif");
    parser.add("building", &f.building, "building file (docs/building-format.md)");
    parser.add("schedule", &f.schedule, "door schedule (default: door_schedule.yaml next to the building)");
    parser.add("strategies", &f.strategies, "comma-separated: aware, blind, nearest, oracle, state-oracle");
    parser.add("sweep", &f.sweep, "execute.possibility values: adds strategies sweep-pN");
    parser.add("seeds", &f.seeds, "comma-separated seeds");
    parser.add("robots", &f.robots, "fleet size, or A..B: one run per size (fleet sizing)");
    parser.add("days", &f.days, "working days per run");
    parser.add("same-weekday", &f.same_weekday, "the days are the same weekday of consecutive weeks");
    parser.add("day-hours", &f.day_hours, "simulated hours per day (from 08:00 UTC)");
    parser.add("rate", &f.rate, "execute submissions per simulated hour");
    parser.add("chain-fraction", &f.chain_fraction, "share of submissions that are chains");
    parser.add("deadline-fraction", &f.deadline_fraction, "share of submissions given a deadline (0: none)");
    parser.add("deadline-min", &f.deadline_min, "minutes from a submission's arrival to its deadline");
    parser.add("speed", &f.speed, "the real fleet's clock speed mirrored (ticks, broadcasts, lease)");
    parser.add("idle-retry-sim-s", &f.idle_retry_sim_s, "the server's idle retry floor, simulated s");
    parser.add("answer-delay-ticks", &f.answer_delay_ticks, "ticks from a task request to its answer");
    parser.add("predictor", &f.predictor, "the server's --predictor (table, auto, slot, ...; default auto, table for the oracle)");
    parser.add("dispatch-policy", &f.dispatch_policy,
               "the server's --dispatch-policy (thesis or expected, docs/cost-model.md)");
    parser.add("expected-min-attempt-p", &f.min_attempt_p,
               "the server's --expected-min-attempt-p (the expected policy's attempt floor)");
    parser.add("expected-idle-min-attempt-p", &f.idle_min_attempt_p,
               "the server's --expected-idle-min-attempt-p (idle attempts; 0 = off)");
    parser.add("expected-floor-whole-chain", &f.floor_whole_chain,
               "the server's --expected-floor-whole-chain (true or false)");
    parser.add("expected-marginal-rank", &f.marginal_rank,
               "the server's --expected-marginal-rank (true or false)");
    parser.add("expected-observation-hold-s", &f.observation_hold_s,
               "the server's --expected-observation-hold-s (how long a door's last measurement stands)");
    parser.add("expected-gather-release-value", &f.gather_release_value,
               "the server's --expected-gather-release-value (gather by value; 0 = off)");
    parser.add("fleet-assignment", &f.fleet_assignment,
               "the server's --fleet-assignment (the expected policy plans with the robots soon free)");
    parser.add("first-monday", &f.first_monday, "the first Monday of the run, YYYY-MM-DD");
    parser.add("out", &f.out, "output folder (results/, timings.tsv, sizing.tsv)");
    parser.add("log-level", &f.log_level, "spdlog level");
    parser.add("jobs", &f.jobs, "runs at once, one process each (e.g. the number of cores)");
    parser.add("trace", &f.trace, "write every attempt to <out>/attempts/<run>.csv (where trips fail)");
    parser.add("remove-stations", &f.remove_stations,
               "comma-separated charging station ids to remove from the building (what happens if)");
    parser.add("tune", &f.tune,
               "tune settings: 'name=v1,v2;name=...' (min-attempt-p, observation-hold-s, "
               "charging-battery-pct, reserve-battery-pct, execute.*): a coordinate search, ranked table in <out>/tune.tsv");
    parser.add("tune-rounds", &f.tune_rounds, "--tune: at most this many passes over the settings");
    parser.add("tune-failed-trip-min", &f.tune_failed_trip_min,
               "--tune: minutes of mean completion time one failed trip per completed task is worth");
    parser.add("tune-max-completed-loss", &f.tune_max_completed_loss,
               "--tune: the share of the start point's completed tasks a candidate may lose");
    if (auto s = parser.parse(argc, argv); !s.ok()) {
        std::cerr << "roomwise-whatif: " << s.message() << "\n";
        return 2;
    }
    const auto policy = allocator::dispatch_policy_from_string(f.dispatch_policy);
    if (!policy) {
        std::cerr << "roomwise-whatif: --dispatch-policy must be thesis or expected, got '"
                  << f.dispatch_policy << "'\n";
        return 2;
    }
    if (!(f.min_attempt_p >= 0.0 && f.min_attempt_p <= 1.0) || !(f.observation_hold_s >= 0.0)) {
        std::cerr << "roomwise-whatif: --expected-min-attempt-p must be in 0..1 and "
                     "--expected-observation-hold-s >= 0, got "
                  << f.min_attempt_p << " and " << f.observation_hold_s << "\n";
        return 2;
    }
    if (!(f.idle_min_attempt_p >= 0.0 && f.idle_min_attempt_p <= 1.0)) {
        std::cerr << "roomwise-whatif: --expected-idle-min-attempt-p must be in 0..1, got "
                  << f.idle_min_attempt_p << "\n";
        return 2;
    }
    if (parser.help_requested()) {
        std::cout << parser.usage();
        return 0;
    }
    spdlog::set_level(spdlog::level::from_str(f.log_level));
    if (f.schedule.empty()) {
        f.schedule = (std::filesystem::path(f.building).parent_path() / "door_schedule.yaml").string();
    }
    auto world = world::load_world(f.building);
    if (!world.ok()) {
        std::cerr << "roomwise-whatif: " << world.status().message() << "\n";
        return 2;
    }
    for (const auto& id : split(f.remove_stations)) {
        char* end = nullptr;
        const long v = std::strtol(id.c_str(), &end, 10);
        if (end == nullptr || *end != '\0') {
            std::cerr << "roomwise-whatif: --remove-stations takes station ids, got '" << id << "'\n";
            return 2;
        }
        f.stations_removed.push_back(static_cast<int>(v));
    }
    if (auto s = whatif::remove_stations(world->building, f.stations_removed); !s.ok()) {
        std::cerr << "roomwise-whatif: " << s.message() << "\n";
        return 2;
    }
    const std::string schedule_text = read_file(f.schedule);
    auto schedule = sim::DoorSchedule::parse(schedule_text);
    if (schedule_text.empty() || !schedule.ok()) {
        std::cerr << "roomwise-whatif: door schedule " << f.schedule << ": "
                  << (schedule_text.empty() ? "cannot be read" : std::string(schedule.status().message()))
                  << "\n";
        return 2;
    }
    int y = 0, m = 0, d = 0;
    if (std::sscanf(f.first_monday.c_str(), "%d-%d-%d", &y, &m, &d) != 3) {
        std::cerr << "roomwise-whatif: --first-monday must be YYYY-MM-DD, got " << f.first_monday << "\n";
        return 2;
    }
    const std::chrono::sys_days monday =
        std::chrono::year{y} / std::chrono::month{static_cast<unsigned>(m)} / std::chrono::day{static_cast<unsigned>(d)};
    if (std::chrono::weekday{monday}.iso_encoding() != 1) {
        std::cerr << "roomwise-whatif: --first-monday " << f.first_monday << " is not a Monday\n";
        return 2;
    }
    std::vector<std::string> strategies = split(f.strategies);
    for (const auto& v : split(f.sweep)) strategies.push_back("sweep-p" + v);
    std::vector<int> seeds;
    for (const auto& s : split(f.seeds)) seeds.push_back(std::stoi(s));
    std::vector<int> fleet;
    if (const auto dots = f.robots.find(".."); dots != std::string::npos) {
        const int a = std::stoi(f.robots.substr(0, dots)), b = std::stoi(f.robots.substr(dots + 2));
        for (int n = a; n <= b; ++n) fleet.push_back(n);
    } else {
        fleet.push_back(std::stoi(f.robots));
    }
    if (strategies.empty() || seeds.empty() || fleet.empty() || f.days < 1 || fleet.front() < 1 ||
        f.jobs < 1) {
        std::cerr << "roomwise-whatif: need strategies, seeds, --days >= 1, --robots >= 1 and --jobs >= 1\n";
        return 2;
    }
    const bool sizing = fleet.size() > 1;
    std::vector<whatif::TuneParameter> tune_parameters;
    if (!f.tune.empty()) {
        auto spec = whatif::parse_tune_spec(f.tune);
        if (!spec.ok()) {
            std::cerr << "roomwise-whatif: " << spec.status().message() << "\n";
            return 2;
        }
        if (f.strategies == Flags{}.strategies) strategies = {"aware"};
        if (strategies.size() != 1 || sizing || f.tune_rounds < 1 ||
            !(f.tune_failed_trip_min >= 0) ||
            !(f.tune_max_completed_loss >= 0 && f.tune_max_completed_loss <= 1)) {
            std::cerr << "roomwise-whatif: --tune takes one strategy, one fleet size, "
                         "--tune-rounds >= 1, --tune-failed-trip-min >= 0 and "
                         "--tune-max-completed-loss in 0..1\n";
            return 2;
        }
        tune_parameters = std::move(*spec);
    }
    std::filesystem::create_directories(std::filesystem::path(f.out) / "results");
    std::filesystem::create_directories(std::filesystem::path(f.out) / "work");
    if (f.trace) std::filesystem::create_directories(std::filesystem::path(f.out) / "attempts");
    if (!tune_parameters.empty()) {
        try {
            return tune(f, tune_parameters, *policy, strategies.front(), seeds, fleet.front(),
                        *world, *schedule, monday);
        } catch (const std::exception& e) {
            std::cerr << "roomwise-whatif: " << e.what() << "\n";
            return 1;
        }
    }
    std::ofstream timings(std::filesystem::path(f.out) / "timings.tsv");
    timings << "seed\tstrategy\tday\twall_s\tsubmissions_not_sent\tmax_submissions_waiting\n";
    std::ofstream sizing_out;
    if (sizing) {
        sizing_out.open(std::filesystem::path(f.out) / "sizing.tsv");
        sizing_out << "robots\tstrategy\tseed\tsubmitted\tcompleted\tthroughput_per_h\tcompletion_mean_min\tcompletion_p95_min\tfirst_attempt_success\n";
    }
    std::cout << absl::StrFormat(
        "roomwise-whatif: %d strateg%s x %d seed(s) x %d fleet size(s), %d day(s) of %.0f h, %.0f submissions/h, mode fast (mirroring %.0fx)\n",
        strategies.size(), strategies.size() == 1 ? "y" : "ies", seeds.size(), fleet.size(), f.days,
        f.day_hours, f.rate, f.speed);
    // The oracle after the others, as roomwise-eval orders them.
    std::stable_partition(strategies.begin(), strategies.end(),
                          [](const std::string& s) { return s != "oracle"; });
    std::vector<Run> runs;
    for (int n : fleet) {
        for (int seed : seeds) {
            for (const auto& strategy : strategies) {
                runs.push_back(make_run(f, run_options(f, *policy, strategy, seed, n),
                                        sizing ? absl::StrFormat("%s-s%d-r%d", strategy, seed, n)
                                               : absl::StrFormat("%s-s%d", strategy, seed)));
            }
        }
    }
    try {
        execute(runs, f, *world, *schedule, monday);
    } catch (const std::exception& e) {
        std::cerr << "roomwise-whatif: " << e.what() << "\n";
        return 1;
    }
    // The tables in run order, whatever order the runs finished in.
    for (const Run& r : runs) {
        for (std::size_t dd = 0; dd < r.wall_per_day.size(); ++dd) {
            timings << r.options.seed << '\t' << r.options.strategy << '\t' << dd + 1 << '\t'
                    << absl::StrFormat("%.2f", r.wall_per_day[dd]) << "\t0\t0\n";
        }
        if (sizing) {
            const auto& mx = r.document["metrics"];
            sizing_out << absl::StrFormat(
                "%d\t%s\t%d\t%d\t%d\t%.1f\t%.1f\t%.1f\t%.3f\n", r.options.robots,
                r.options.strategy, r.options.seed, mx["execute_submitted"].get<long>(),
                mx["execute_completed"].get<long>(),
                mx["execute_completed"].get<double>() / (f.days * f.day_hours),
                mx["completion_mean_s"].get<double>() / 60.0,
                mx["completion_p95_s"].get<double>() / 60.0,
                mx["first_attempt_success"].get<double>());
        }
    }
    timings.flush();
    if (sizing) sizing_out.close();
    if (sizing) {
        std::cout << "\nFleet sizing (" << f.out << "/sizing.tsv)\n\n";
        std::cout << "| robots | strategy | seed | submitted | completed | completed per hour | completion mean (min) | completion p95 (min) | first-attempt success |\n|---|---|---|---|---|---|---|---|---|\n";
        std::ifstream in(std::filesystem::path(f.out) / "sizing.tsv");
        std::string line;
        std::getline(in, line);
        while (std::getline(in, line)) {
            std::string cell, row = "|";
            std::stringstream cells(line);
            while (std::getline(cells, cell, '\t')) row += " " + cell + " |";
            std::cout << row << "\n";
        }
    }
    return 0;
}
