// roomwise-eval-metrics: the measuring half of the evaluation (scripts/roomwise-eval runs the
// real fleet per strategy and calls this).
//
//   roomwise-eval-metrics learning --server ADDR --truth CSV --day N >> mae.jsonl
//       one line: the learned open possibilities' mean absolute error against the truth.
//   roomwise-eval-metrics collect --server ADDR --db URL --strategy NAME --seed S --robots N
//       --hours H --days D --day-starts T1,T2,.. --day-hours H --building FILE
//       --mae-log mae.jsonl --mode real --out result.json
//       metrics of one run (a strategy, a seed, D days) from the tasks table, including the
//       robots' odometry, stored in exe_rs and in result.json.
// The report (Markdown tables and plots from result.json files) is tools/roomwise_eval_report.py.
#include <google/protobuf/util/json_util.h>
#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "common/flags.hpp"
#include "db/connection_pool.hpp"
#include "db/experiment_repository.hpp"
#include "roomwise/v1/environment.grpc.pb.h"
#include "roomwise/v1/tasks.grpc.pb.h"
#include "roomwise/v1/weights.grpc.pb.h"

namespace v1 = roomwise::v1;
using nlohmann::json;

namespace {

/// The subcommand's flags (CLI11 through FlagParser; unknown ones are an error), as a map
/// holding only those given.
absl::StatusOr<std::map<std::string, std::string>> parse_flags(
    int argc, char** argv, const std::vector<std::string>& names, bool& help) {
    std::map<std::string, std::string> f;
    roomwise::common::FlagParser parser(absl::StrCat("roomwise-eval-metrics ", argv[1]),
                                        roomwise::common::FlagParser::Environment::kIgnore);
    for (const auto& n : names) parser.add(n, &f[n], n);
    // argv[1] is the subcommand: parse from it on as if it were the program name.
    if (auto s = parser.parse(argc - 1, argv + 1); !s.ok()) return s;
    help = parser.help_requested();
    if (help) std::cout << parser.usage();
    std::erase_if(f, [](const auto& kv) { return kv.second.empty(); });
    return f;
}

std::unique_ptr<grpc::ClientContext> ctx() {
    auto c = std::make_unique<grpc::ClientContext>();
    c->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
    return c;
}

double seconds_of(const google::protobuf::Timestamp& t) { return t.seconds() + t.nanos() * 1e-9; }

std::vector<v1::Task> all_tasks(v1::TaskService::Stub& stub) {
    std::vector<v1::Task> out;
    std::string token;
    do {
        v1::ListTasksRequest req;
        req.set_page_size(1000);
        req.set_page_token(token);
        v1::ListTasksResponse resp;
        auto c = ctx();
        auto st = stub.ListTasks(c.get(), req, &resp);
        if (!st.ok()) throw std::runtime_error("ListTasks: " + st.error_message());
        out.insert(out.end(), resp.tasks().begin(), resp.tasks().end());
        token = resp.next_page_token();
    } while (!token.empty());
    return out;
}

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const double pos = q * (v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (pos - lo);
}

json learning(const std::map<std::string, std::string>& f) {
    auto ch = grpc::CreateChannel(f.at("server"), grpc::InsecureChannelCredentials());
    auto env = v1::EnvironmentService::NewStub(ch);
    std::map<std::tuple<int, int, int>, double> truth;
    std::ifstream in(f.at("truth"));
    std::string line;
    while (std::getline(in, line)) {
        int door, room, weekday, hour;
        char kind[64];
        double p;
        if (std::sscanf(line.c_str(), "%d,%d,%63[^,],%d,%d,%lf", &door, &room, kind, &weekday,
                        &hour, &p) == 6) {
            truth[{door, weekday, hour}] = p;
        }
    }
    v1::ListOpenPossibilitiesResponse resp;
    auto c = ctx();
    auto st = env->ListOpenPossibilities(c.get(), {}, &resp);
    if (!st.ok()) throw std::runtime_error("ListOpenPossibilities: " + st.error_message());
    double sum = 0, sum_w = 0, sum_prior_w = 0;
    long n = 0, n_w = 0, measured_w = 0, measurements_w = 0;
    // The same per working weekday (Monday = index 0): a day's measurements only move the slots
    // of its own weekday, so the error over all working days dilutes one day's learning by five.
    std::vector<double> sum_wd(5, 0), sum_prior_wd(5, 0);
    std::vector<long> n_wd(5, 0);
    for (const auto& row : resp.possibilities()) {
        const int hour = std::atoi(row.start_time().substr(0, 2).c_str());
        auto it = truth.find({row.door_id(), row.weekday(), hour});
        if (it == truth.end()) continue;
        sum += std::abs(row.possibility() - it->second);
        ++n;
        // Working hours of working days: the slots the evaluation's days cover.
        if (row.weekday() <= 5 && hour >= 8 && hour < 18) {
            sum_w += std::abs(row.possibility() - it->second);
            sum_prior_w += std::abs(row.init_possibility() - it->second);
            ++n_w;
            sum_wd[row.weekday() - 1] += std::abs(row.possibility() - it->second);
            sum_prior_wd[row.weekday() - 1] += std::abs(row.init_possibility() - it->second);
            ++n_wd[row.weekday() - 1];
            if (row.total() > 0) {
                ++measured_w;
                measurements_w += row.total();
            }
        }
    }
    json by_wd = json::array(), prior_by_wd = json::array();
    for (int d = 0; d < 5; ++d) {
        by_wd.push_back(n_wd[d] ? sum_wd[d] / n_wd[d] : NAN);
        prior_by_wd.push_back(n_wd[d] ? sum_prior_wd[d] / n_wd[d] : NAN);
    }
    return {{"day", std::stoi(f.count("day") ? f.at("day") : "0")},
            {"mae_working_hours_by_weekday", by_wd},
            {"mae_prior_working_hours_by_weekday", prior_by_wd},
            {"mae_all_slots", n ? sum / n : NAN},
            {"mae_working_hours", n_w ? sum_w / n_w : NAN},
            {"mae_prior_working_hours", n_w ? sum_prior_w / n_w : NAN},
            // How much the model has to go on: working-hour slots with a measurement, and the
            // mean number of measurements in those.
            {"measured_working_slots", measured_w},
            {"measurements_per_measured_slot",
             measured_w ? double(measurements_w) / measured_w : NAN}};
}

json collect(const std::map<std::string, std::string>& f) {
    auto ch = grpc::CreateChannel(f.at("server"), grpc::InsecureChannelCredentials());
    auto tasks_stub = v1::TaskService::NewStub(ch);
    auto weights_stub = v1::WeightsService::NewStub(ch);
    const auto tasks = all_tasks(*tasks_stub);

    long submitted = 0, completed = 0, attempted = 0, first_attempt = 0, failed_trips = 0;
    long gather_done = 0, charging_done = 0;
    double charging_s = 0, gathering_s = 0;
    // Odometry (docs/evaluation.md): what the robots reported driving, every attempt included.
    struct Drive {
        double distance_m = 0, energy_pct = 0, drive_s = 0;
        void add(const v1::Task& t) {
            distance_m += t.distance_m();
            energy_pct += t.energy_pct();
            drive_s += t.drive_seconds();
        }
    };
    Drive on_completed, on_uncompleted, on_gather, on_charging;
    long completed_with_odometry = 0, completed_with_distance = 0;
    double plugged_s = 0;  // charging tasks: time at the station (the task's time minus driving)
    std::vector<double> completion_s;
    // Per measured day (the day the task was submitted): first-attempt success day by day.
    struct DayCount {
        long submitted = 0, attempted = 0, first_attempt = 0, completed = 0, failed_trips = 0;
    };
    std::vector<DayCount> per_day;
    std::map<std::string, std::vector<std::pair<double, double>>> busy;  // per robot intervals
    double first_created = INFINITY, last_finish = -INFINITY;
    // The run's clock: simulated seconds inside the measured days only, so a task carried over
    // to the next day does not count the night (or the weekend) as waiting.
    std::vector<double> day_starts;
    if (f.count("day-starts")) {
        std::stringstream list(f.at("day-starts"));
        for (std::string item; std::getline(list, item, ',');) {
            if (!item.empty()) day_starts.push_back(std::stod(item));
        }
    }
    const double day_s = f.count("day-hours") ? std::stod(f.at("day-hours")) * 3600.0 : INFINITY;
    const auto run_clock = [&](double t) {
        if (day_starts.empty()) return t;
        std::size_t i = 0;
        while (i + 1 < day_starts.size() && t >= day_starts[i + 1]) ++i;
        return static_cast<double>(i) * day_s + std::clamp(t - day_starts[i], 0.0, day_s);
    };
    per_day.resize(std::max<std::size_t>(1, day_starts.size()));
    const auto day_of = [&](double t) {
        std::size_t i = 0;
        while (i + 1 < day_starts.size() && t >= day_starts[i + 1]) ++i;
        return i;
    };
    for (const auto& t : tasks) {
        const bool done = t.status() == v1::TASK_STATUS_RAN_TO_COMPLETION;
        const double start = seconds_of(t.start_time()), finish = seconds_of(t.finish_time());
        // Durations on the run's clock: a task held at a day's end and ended when the server
        // restarts for the next day (a lease expiry) does not count the night or the week.
        const double run_start = run_clock(start), run_finish = run_clock(finish);
        if (done && t.has_start_time()) busy[t.robot_id()].push_back({run_start, run_finish});
        if (done) last_finish = std::max(last_finish, finish);
        if (t.type() == v1::TASK_TYPE_EXECUTE) {
            (done ? on_completed : on_uncompleted).add(t);
            if (done && t.has_distance_m()) ++completed_with_odometry;
            if (done && t.distance_m() > 0) ++completed_with_distance;
        } else if (t.type() == v1::TASK_TYPE_CHARGING) {
            on_charging.add(t);
            if (t.has_start_time() && t.has_finish_time()) {
                plugged_s += std::max(0.0, run_finish - run_start - t.drive_seconds());
            }
        } else if (t.type() == v1::TASK_TYPE_GATHER_ENVIRONMENT_INFO) {
            on_gather.add(t);
        }
        if (t.type() == v1::TASK_TYPE_EXECUTE) {
            ++submitted;
            first_created = std::min(first_created, seconds_of(t.created_at()));
            failed_trips += t.attempts();
            if (done || t.attempts() > 0) ++attempted;
            auto& pd = per_day[day_of(seconds_of(t.created_at()))];
            ++pd.submitted;
            pd.failed_trips += t.attempts();
            if (done || t.attempts() > 0) ++pd.attempted;
            if (done) {
                ++pd.completed;
                if (t.attempts() == 0) ++pd.first_attempt;
            }
            if (done) {
                ++completed;
                if (t.attempts() == 0) ++first_attempt;
                completion_s.push_back(run_clock(finish) - run_clock(seconds_of(t.created_at())));
            }
        } else if (done && t.type() == v1::TASK_TYPE_CHARGING) {
            ++charging_done;
            charging_s += run_finish - run_start;
        } else if (done && t.type() == v1::TASK_TYPE_GATHER_ENVIRONMENT_INFO) {
            ++gather_done;
            gathering_s += run_finish - run_start;
        }
    }
    // Busy time: the union of each robot's task intervals (a chain's tasks share a start).
    double busy_s = 0;
    for (auto& [robot, iv] : busy) {
        std::sort(iv.begin(), iv.end());
        double cur_s = -INFINITY, cur_e = -INFINITY;
        for (const auto& [s, e] : iv) {
            if (s > cur_e) {
                if (cur_e > cur_s) busy_s += cur_e - cur_s;
                cur_s = s;
                cur_e = e;
            } else {
                cur_e = std::max(cur_e, e);
            }
        }
        if (cur_e > cur_s) busy_s += cur_e - cur_s;
    }
    const int robots = std::stoi(f.at("robots"));
    const double hours = std::stod(f.at("hours"));
    const double robot_s = robots * hours * 3600.0;
    double mean = 0;
    for (double c : completion_s) mean += c;
    if (!completion_s.empty()) mean /= completion_s.size();

    json curve = json::array();
    if (f.count("mae-log")) {
        std::ifstream in(f.at("mae-log"));
        std::string line;
        while (std::getline(in, line)) {
            if (!line.empty()) curve.push_back(json::parse(line));
        }
    }
    // Day by day (by submission): the learning should show in later days' first attempts. The
    // MAE of the day's own weekday slots (after the day) comes from the learning log.
    json days_json = json::array();
    for (std::size_t d = 0; d < per_day.size(); ++d) {
        const auto& c = per_day[d];
        json day = {{"day", d + 1},
                    {"execute_submitted", c.submitted},
                    {"execute_completed", c.completed},
                    {"first_attempt_success", c.attempted ? double(c.first_attempt) / c.attempted : NAN},
                    {"failed_trips_per_completed", c.completed ? double(c.failed_trips) / c.completed : NAN}};
        if (d < day_starts.size()) {
            // ISO weekday of the day's start (1970-01-01 was a Thursday).
            const long days_since_epoch = static_cast<long>(std::floor(day_starts[d] / 86400.0));
            const int weekday = static_cast<int>(((days_since_epoch + 3) % 7 + 7) % 7) + 1;
            day["weekday"] = weekday;
            if (d < curve.size() && weekday <= 5 && curve[d].contains("mae_working_hours_by_weekday")) {
                day["mae_day_weekday"] = curve[d]["mae_working_hours_by_weekday"][weekday - 1];
                day["mae_prior_day_weekday"] = curve[d]["mae_prior_working_hours_by_weekday"][weekday - 1];
            }
        }
        days_json.push_back(day);
    }
    const double fleet_distance = on_completed.distance_m + on_uncompleted.distance_m +
                                  on_gather.distance_m + on_charging.distance_m;
    const double fleet_energy = on_completed.energy_pct + on_uncompleted.energy_pct +
                                on_gather.energy_pct + on_charging.energy_pct;
    const double fleet_drive = on_completed.drive_s + on_uncompleted.drive_s + on_gather.drive_s +
                               on_charging.drive_s;
    const auto per_completed = [&](double v) { return completed ? v / completed : NAN; };
    const double days = f.count("days") ? std::max(1.0, std::stod(f.at("days"))) : 1.0;
    const double idle_h = std::max(0.0, hours - (fleet_drive + plugged_s) / 3600.0 / robots);
    json metrics = {
        {"distance_per_completed_m", per_completed(fleet_distance)},
        {"energy_per_completed_pct", per_completed(fleet_energy)},
        {"drive_per_completed_s", per_completed(fleet_drive)},
        {"distance_completed_tasks_m", on_completed.distance_m},
        {"distance_uncompleted_tasks_m", on_uncompleted.distance_m},
        {"distance_gather_m", on_gather.distance_m},
        {"distance_charging_m", on_charging.distance_m},
        {"fleet_distance_m", fleet_distance},
        {"fleet_energy_pct", fleet_energy},
        {"completed_with_odometry", completed_with_odometry},
        {"completed_with_distance", completed_with_distance},
        {"driving_h_per_robot_day", fleet_drive / 3600.0 / robots / days},
        {"charging_h_per_robot_day", plugged_s / 3600.0 / robots / days},
        {"gathering_h_per_robot_day", gathering_s / 3600.0 / robots / days},
        {"idle_h_per_robot_day", idle_h / days},
        {"execute_submitted", submitted},
        {"execute_completed", completed},
        {"execute_attempted", attempted},
        {"first_attempt_success", attempted ? double(first_attempt) / attempted : NAN},
        {"failed_trips", failed_trips},
        {"failed_trips_per_completed", completed ? double(failed_trips) / completed : NAN},
        {"completion_mean_s", completion_s.empty() ? NAN : mean},
        {"completion_p50_s", percentile(completion_s, 0.5)},
        {"completion_p95_s", percentile(completion_s, 0.95)},
        {"completion_p25_s", percentile(completion_s, 0.25)},
        {"completion_p75_s", percentile(completion_s, 0.75)},
        {"charging_tasks", charging_done},
        {"gather_tasks", gather_done},
        {"charging_share", charging_s / robot_s},
        {"gathering_share", gathering_s / robot_s},
        {"idle_share", idle_h / hours},
        {"busy_union_share", busy_s / robot_s},
        {"learning_curve", curve},
        {"per_day", days_json},
    };
    v1::Weights w;
    {
        auto c = ctx();
        weights_stub->GetWeights(c.get(), {}, &w);
    }
    std::string weights_json;
    google::protobuf::util::MessageToJsonString(w, &weights_json);
    json result = {{"strategy", f.at("strategy")},
                   {"seed", f.count("seed") ? std::stoi(f.at("seed")) : 1},
                   {"building", f.count("building") ? f.at("building") : ""},
                   {"mode", f.count("mode") ? f.at("mode") : "real"},
                   {"robots", robots},
                   {"hours", hours},
                   {"days", curve.size()},
                   {"weights", json::parse(weights_json)},
                   {"metrics", metrics}};
    if (f.count("db")) {
        roomwise::db::ConnectionPoolConfig pc;
        pc.url = f.at("db");
        pc.size = 1;
        roomwise::db::ConnectionPool pool(pc);
        roomwise::db::ExperimentRepository repo(pool);
        roomwise::db::ExperimentResult r;
        r.strategy = f.at("strategy");
        using namespace std::chrono;
        const auto to_tp = [](double s) {
            return roomwise::domain::Timestamp(duration_cast<roomwise::domain::Duration>(duration<double>(s)));
        };
        r.started_at = to_tp(std::isfinite(first_created) ? first_created : 0);
        r.finished_at = to_tp(std::isfinite(last_finish) ? std::max(last_finish, first_created) : 0);
        r.weights_json = weights_json;
        r.metrics_json = metrics.dump();
        r.notes = "roomwise-eval, mode " + result["mode"].get<std::string>();
        result["exe_rs_id"] = repo.record(r);
    }
    return result;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: roomwise-eval-metrics learning|collect --flag value ...\n";
        return 2;
    }
    const std::string cmd = argv[1];
    std::vector<std::string> names;
    if (cmd == "learning") {
        names = {"server", "truth", "day"};
    } else if (cmd == "collect") {
        names = {"server", "db",        "strategy",  "seed",     "robots",  "hours",
                 "days",   "day-starts", "day-hours", "building", "mae-log", "mode", "out"};
    } else {
        std::cerr << "roomwise-eval-metrics: unknown command " << cmd
                  << " (learning or collect; the report is tools/roomwise_eval_report.py)\n";
        return 2;
    }
    bool help = false;
    auto parsed = parse_flags(argc, argv, names, help);
    if (!parsed.ok()) {
        std::cerr << "roomwise-eval-metrics " << cmd << ": " << parsed.status().message() << "\n";
        return 2;
    }
    if (help) return 0;
    const auto& f = *parsed;
    try {
        if (cmd == "learning") {
            std::cout << learning(f).dump() << "\n";
            return 0;
        }
        const auto r = collect(f);
        std::ofstream(f.at("out")) << r.dump(2) << "\n";
        std::cout << r["strategy"].get<std::string>() << ": " << r["metrics"].dump() << "\n";
        return 0;
    } catch (const std::out_of_range& e) {
        std::cerr << "roomwise-eval-metrics " << cmd << ": a required flag is missing\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "roomwise-eval-metrics " << cmd << ": " << e.what() << "\n";
        return 1;
    }
}
