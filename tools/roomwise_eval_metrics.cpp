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
//   roomwise-eval-metrics report --results DIR[,DIR...] --out-dir docs/evaluation
//       [--timings timings.tsv[,timings.tsv...]] [--max-unsent 0.01]
//       the Markdown tables (mean and 95 % t-interval over seeds, paired differences, learning
//       curve, day by day with --days >= 2, the ranked weight sweep, runs) and SVG plots
//       comparing the strategies.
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

#include "db/connection_pool.hpp"
#include "db/experiment_repository.hpp"
#include "eval_results/run_results.hpp"
#include "roomwise/v1/environment.grpc.pb.h"
#include "roomwise/v1/tasks.grpc.pb.h"
#include "roomwise/v1/weights.grpc.pb.h"

namespace v1 = roomwise::v1;
using nlohmann::json;

namespace {

std::map<std::string, std::string> parse_flags(int argc, char** argv, int from) {
    std::map<std::string, std::string> f;
    for (int i = from; i + 1 < argc; i += 2) {
        std::string k = argv[i];
        if (k.rfind("--", 0) == 0) f[k.substr(2)] = argv[i + 1];
    }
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

namespace eval = roomwise::eval;

json learning(const std::map<std::string, std::string>& f) {
    auto ch = grpc::CreateChannel(f.at("server"), grpc::InsecureChannelCredentials());
    auto env = v1::EnvironmentService::NewStub(ch);
    const auto truth = eval::read_truth_csv(f.at("truth"));
    v1::ListOpenPossibilitiesResponse resp;
    auto c = ctx();
    auto st = env->ListOpenPossibilities(c.get(), {}, &resp);
    if (!st.ok()) throw std::runtime_error("ListOpenPossibilities: " + st.error_message());
    std::vector<eval::PossibilitySlot> slots;
    for (const auto& row : resp.possibilities()) {
        slots.push_back({row.door_id(), row.weekday(), std::atoi(row.start_time().substr(0, 2).c_str()),
                         row.possibility(), row.init_possibility(), static_cast<long>(row.total())});
    }
    return eval::learning_metrics(truth, slots, std::stoi(f.count("day") ? f.at("day") : "0"));
}

eval::TaskRecord record_of(const v1::Task& t) {
    eval::TaskRecord r;
    r.type = t.type() == v1::TASK_TYPE_CHARGING                  ? eval::TaskRecord::Type::kCharging
             : t.type() == v1::TASK_TYPE_GATHER_ENVIRONMENT_INFO ? eval::TaskRecord::Type::kGather
                                                                 : eval::TaskRecord::Type::kExecute;
    r.completed = t.status() == v1::TASK_STATUS_RAN_TO_COMPLETION;
    r.robot_id = t.robot_id();
    r.attempts = t.attempts();
    r.created_s = seconds_of(t.created_at());
    if (t.has_start_time()) r.start_s = seconds_of(t.start_time());
    if (t.has_finish_time()) r.finish_s = seconds_of(t.finish_time());
    r.has_odometry = t.has_distance_m();
    r.distance_m = t.distance_m();
    r.energy_pct = t.energy_pct();
    r.drive_s = t.drive_seconds();
    return r;
}

json collect(const std::map<std::string, std::string>& f) {
    auto ch = grpc::CreateChannel(f.at("server"), grpc::InsecureChannelCredentials());
    auto tasks_stub = v1::TaskService::NewStub(ch);
    auto weights_stub = v1::WeightsService::NewStub(ch);
    std::vector<eval::TaskRecord> records;
    double first_created = INFINITY, last_finish = -INFINITY;
    for (const auto& t : all_tasks(*tasks_stub)) {
        records.push_back(record_of(t));
        if (t.status() == v1::TASK_STATUS_RAN_TO_COMPLETION) {
            last_finish = std::max(last_finish, seconds_of(t.finish_time()));
        }
        if (t.type() == v1::TASK_TYPE_EXECUTE) {
            first_created = std::min(first_created, seconds_of(t.created_at()));
        }
    }
    eval::RunInfo run;
    run.strategy = f.at("strategy");
    run.seed = f.count("seed") ? std::stoi(f.at("seed")) : 1;
    run.building = f.count("building") ? f.at("building") : "";
    run.mode = f.count("mode") ? f.at("mode") : "real";
    run.robots = std::stoi(f.at("robots"));
    run.hours = std::stod(f.at("hours"));
    run.days = f.count("days") ? std::stod(f.at("days")) : 1.0;
    if (f.count("day-starts")) {
        std::stringstream list(f.at("day-starts"));
        for (std::string item; std::getline(list, item, ',');) {
            if (!item.empty()) run.day_starts.push_back(std::stod(item));
        }
    }
    run.day_hours = f.count("day-hours") ? std::stod(f.at("day-hours")) : 0.0;
    if (f.count("mae-log")) {
        std::ifstream in(f.at("mae-log"));
        std::string line;
        while (std::getline(in, line)) {
            if (!line.empty()) run.learning_curve.push_back(json::parse(line));
        }
    }
    const json metrics = eval::run_metrics(records, run);
    v1::Weights w;
    {
        auto c = ctx();
        weights_stub->GetWeights(c.get(), {}, &w);
    }
    std::string weights_json;
    google::protobuf::util::MessageToJsonString(w, &weights_json);
    json result = eval::run_document(run, json::parse(weights_json), metrics);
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

// ---- report ----------------------------------------------------------------------------------

std::string fmt(double v, int digits = 3) {
    if (!std::isfinite(v)) return "n/a";
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

const char* kColours[] = {"#2b8a3e", "#c92a2a", "#1971c2", "#e67700", "#862e9c", "#495057"};

/// Student's t, two-sided 95 %, for `df` degrees of freedom (1.96 beyond 30).
double t95(int df) {
    static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                               2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                               2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
    if (df < 1) return NAN;
    return df <= 30 ? t[df - 1] : 1.96;
}

/// Mean and the half-width of its 95 % t-interval over runs (NaN half-width for one run).
struct Stat {
    double mean = NAN;
    double half = NAN;
    int n = 0;
};

Stat stat_of(const std::vector<double>& raw) {
    std::vector<double> v;
    for (double x : raw) {
        if (std::isfinite(x)) v.push_back(x);
    }
    Stat s;
    s.n = static_cast<int>(v.size());
    if (v.empty()) return s;
    double sum = 0;
    for (double x : v) sum += x;
    s.mean = sum / v.size();
    if (v.size() >= 2) {
        double ss = 0;
        for (double x : v) ss += (x - s.mean) * (x - s.mean);
        s.half = t95(s.n - 1) * std::sqrt(ss / (v.size() - 1)) / std::sqrt(double(v.size()));
    }
    return s;
}

std::string fmt(const Stat& s, int digits = 3, double scale = 1.0) {
    if (s.n == 0) return "n/a";
    std::string out = fmt(s.mean * scale, digits);
    if (std::isfinite(s.half)) out += " ± " + fmt(s.half * scale, digits);
    return out;
}

double num(const json& m, const char* key) {
    return m.contains(key) && m[key].is_number() ? m[key].get<double>() : NAN;
}

/// The runs (one per seed) of one strategy.
struct StrategyRuns {
    std::string strategy;
    std::vector<json> runs;
    [[nodiscard]] Stat stat(const char* key, double scale = 1.0) const {
        std::vector<double> v;
        for (const auto& r : runs) v.push_back(num(r["metrics"], key) * scale);
        return stat_of(v);
    }
    /// Learned-model error after day `d` (1-based), over the runs.
    [[nodiscard]] Stat mae_after(std::size_t d) const {
        std::vector<double> v;
        for (const auto& r : runs) {
            const auto& c = r["metrics"]["learning_curve"];
            if (d == 0 && !c.empty()) v.push_back(num(c[0], "mae_prior_working_hours"));
            if (d >= 1 && d <= c.size()) v.push_back(num(c[d - 1], "mae_working_hours"));
        }
        return stat_of(v);
    }
    /// A per-day metric (metrics.per_day[d - 1][key]) over the runs.
    [[nodiscard]] Stat day_stat(std::size_t d, const char* key) const {
        std::vector<double> v;
        for (const auto& r : runs) {
            const auto& m = r["metrics"];
            if (m.contains("per_day") && d >= 1 && d <= m["per_day"].size()) {
                v.push_back(num(m["per_day"][d - 1], key));
            }
        }
        return stat_of(v);
    }
    /// MAE of the slots of day `d`'s own weekday after it (d = 0: their prior); NaN when the
    /// runs predate the per-weekday MAE.
    [[nodiscard]] Stat mae_weekday_after(std::size_t d) const {
        return d == 0 ? day_stat(1, "mae_prior_day_weekday") : day_stat(d, "mae_day_weekday");
    }
    [[nodiscard]] std::size_t days() const {
        std::size_t d = 0;
        for (const auto& r : runs) d = std::max(d, r["metrics"]["learning_curve"].size());
        return d;
    }
};

std::string svg_head(int w, int h, const std::string& title) {
    std::ostringstream s;
    s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << w / 2 << "' y='20' text-anchor='middle' font-size='14'>" << title << "</text>\n";
    return s.str();
}

/// Bars of the mean with a 95 % interval whisker.
std::string bar_chart(const std::vector<std::pair<std::string, Stat>>& bars, const std::string& title,
                      double max_value) {
    const int w = 560, h = 300, left = 60, bottom = 250, top = 40;
    double top_value = max_value;
    if (top_value <= 0) {
        for (const auto& [name, st] : bars) {
            const double hi = st.mean + (std::isfinite(st.half) ? st.half : 0);
            if (std::isfinite(hi)) top_value = std::max(top_value, hi * 1.15);
        }
        if (top_value <= 0) top_value = 1;
    }
    std::ostringstream s;
    s << svg_head(w, h, title);
    const double scale = (bottom - top) / top_value;
    for (int i = 0; i <= 4; ++i) {
        const double v = top_value * i / 4;
        const double y = bottom - v * scale;
        s << "<line x1='" << left << "' x2='" << w - 20 << "' y1='" << y << "' y2='" << y
          << "' stroke='#ddd'/><text x='" << left - 5 << "' y='" << y + 4 << "' text-anchor='end'>"
          << fmt(v, 2) << "</text>\n";
    }
    const double slot = double(w - left - 20) / std::max<std::size_t>(1, bars.size());
    for (std::size_t i = 0; i < bars.size(); ++i) {
        const auto& st = bars[i].second;
        const double v = std::isfinite(st.mean) ? st.mean : 0;
        const double x = left + i * slot + slot * 0.15, bw = slot * 0.7, cx = x + bw / 2;
        s << "<rect x='" << x << "' y='" << bottom - v * scale << "' width='" << bw << "' height='"
          << v * scale << "' fill='" << kColours[i % 6] << "'/>\n";
        double label_y = bottom - v * scale - 4;
        if (std::isfinite(st.half)) {
            const double lo = std::max(0.0, v - st.half), hi = std::min(top_value, v + st.half);
            s << "<line x1='" << cx << "' x2='" << cx << "' y1='" << bottom - lo * scale << "' y2='"
              << bottom - hi * scale << "' stroke='black'/>\n<line x1='" << cx - 6 << "' x2='" << cx + 6
              << "' y1='" << bottom - hi * scale << "' y2='" << bottom - hi * scale << "' stroke='black'/>\n"
              << "<line x1='" << cx - 6 << "' x2='" << cx + 6 << "' y1='" << bottom - lo * scale
              << "' y2='" << bottom - lo * scale << "' stroke='black'/>\n";
            label_y = bottom - hi * scale - 4;
        }
        s << "<text x='" << cx << "' y='" << label_y << "' text-anchor='middle'>" << fmt(st.mean, 2)
          << "</text>\n<text x='" << cx << "' y='" << bottom + 16 << "' text-anchor='middle'>"
          << bars[i].first << "</text>\n";
    }
    s << "<text x='" << w / 2 << "' y='" << h - 10 << "' text-anchor='middle' fill='#555'>"
      << "mean over seeds; whiskers: 95 % t-interval</text>\n</svg>\n";
    return s.str();
}

/// Completion time percentiles (means over the runs) per strategy.
std::string box_chart(const std::vector<StrategyRuns>& all) {
    const int w = 560, h = 300, left = 60, bottom = 250, top = 40;
    double max_v = 0;
    for (const auto& sr : all) {
        const double v = sr.stat("completion_p95_s").mean;
        if (std::isfinite(v)) max_v = std::max(max_v, v / 60);
    }
    if (max_v <= 0) max_v = 1;
    const double scale = (bottom - top) / max_v;
    std::ostringstream s;
    s << svg_head(w, h, "Completion time from submission, simulated minutes (p25-p75 box, median, p95)");
    for (int i = 0; i <= 4; ++i) {
        const double v = max_v * i / 4, y = bottom - v * scale;
        s << "<line x1='" << left << "' x2='" << w - 20 << "' y1='" << y << "' y2='" << y
          << "' stroke='#ddd'/><text x='" << left - 5 << "' y='" << y + 4 << "' text-anchor='end'>"
          << fmt(v, 0) << "</text>\n";
    }
    const double slot = double(w - left - 20) / std::max<std::size_t>(1, all.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        auto get = [&](const char* k) {
            const double v = all[i].stat(k).mean;
            return std::isfinite(v) ? v / 60 : 0.0;
        };
        const double p25 = get("completion_p25_s"), p50 = get("completion_p50_s"),
                     p75 = get("completion_p75_s"), p95 = get("completion_p95_s");
        const double x = left + i * slot + slot * 0.25, bw = slot * 0.5, cx = x + bw / 2;
        s << "<line x1='" << cx << "' x2='" << cx << "' y1='" << bottom - p95 * scale << "' y2='"
          << bottom - p75 * scale << "' stroke='black'/>\n"
          << "<rect x='" << x << "' y='" << bottom - p75 * scale << "' width='" << bw << "' height='"
          << (p75 - p25) * scale << "' fill='" << kColours[i % 6] << "' fill-opacity='0.6' stroke='black'/>\n"
          << "<line x1='" << x << "' x2='" << x + bw << "' y1='" << bottom - p50 * scale << "' y2='"
          << bottom - p50 * scale << "' stroke='black' stroke-width='2'/>\n"
          << "<text x='" << cx << "' y='" << bottom + 16 << "' text-anchor='middle'>" << all[i].strategy
          << "</text>\n";
    }
    s << "<text x='" << w / 2 << "' y='" << h - 10 << "' text-anchor='middle' fill='#555'>"
      << "percentiles averaged over seeds</text>\n</svg>\n";
    return s.str();
}

/// The learned model's error day by day (mean over seeds), from the prior at day 0.
std::string learning_chart(const std::vector<StrategyRuns>& all) {
    const int w = 560, h = 300, left = 60, bottom = 250, top = 40, right = 140;
    std::size_t days = 1;
    for (const auto& sr : all) days = std::max(days, sr.days());
    // The day's own weekday slots when the runs have them (the all-weekdays error dilutes one
    // weekday's learning by five).
    const bool by_weekday = std::all_of(all.begin(), all.end(), [](const auto& sr) {
        return sr.mae_weekday_after(1).n > 0;
    });
    const auto mae = [&](const StrategyRuns& sr, std::size_t d) {
        return by_weekday ? sr.mae_weekday_after(d) : sr.mae_after(d);
    };
    const double max_v = 0.5, scale = (bottom - top) / max_v;
    const double dx = double(w - left - right) / std::max<std::size_t>(1, days);
    std::ostringstream s;
    s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << (w - right) / 2 + left / 2 << "' y='20' text-anchor='middle' font-size='14'>"
      << "Learned vs true open possibility, MAE (working hours"
      << (by_weekday ? " of the days' weekday" : "") << ")</text>\n";
    for (int i = 0; i <= 5; ++i) {
        const double v = max_v * i / 5, y = bottom - v * scale;
        s << "<line x1='" << left << "' x2='" << w - right << "' y1='" << y << "' y2='" << y
          << "' stroke='#ddd'/><text x='" << left - 5 << "' y='" << y + 4 << "' text-anchor='end'>"
          << fmt(v, 1) << "</text>\n";
    }
    for (std::size_t d = 0; d <= days; ++d) {
        s << "<text x='" << left + d * dx << "' y='" << bottom + 16 << "' text-anchor='middle'>"
          << (d == 0 ? std::string("prior") : "day " + std::to_string(d)) << "</text>\n";
    }
    for (std::size_t i = 0; i < all.size(); ++i) {
        std::ostringstream pts;
        for (std::size_t d = 0; d <= all[i].days(); ++d) {
            const double v = mae(all[i], d).mean;
            if (std::isfinite(v)) pts << left + d * dx << "," << bottom - v * scale << " ";
        }
        s << "<polyline fill='none' stroke-width='2' stroke='" << kColours[i % 6] << "' points='"
          << pts.str() << "'/>\n<text x='" << w - right + 10 << "' y='" << top + 16 * i << "' fill='"
          << kColours[i % 6] << "'>" << all[i].strategy << "</text>\n";
    }
    s << "<text x='" << (w - right) / 2 + left / 2 << "' y='" << h - 10
      << "' text-anchor='middle' fill='#555'>mean over seeds</text>\n</svg>\n";
    return s.str();
}

int strategy_rank(const std::string& s) {
    static const std::vector<std::string> order = {"aware", "blind", "nearest", "oracle"};
    const auto it = std::find(order.begin(), order.end(), s);
    return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

/// Per-seed differences a - b of the per-day metric `key` on day `d`.
Stat paired_day(const StrategyRuns& a, const StrategyRuns& b, std::size_t d, const char* key) {
    std::vector<double> v;
    const auto day_value = [&](const json& r) {
        const auto& m = r["metrics"];
        return m.contains("per_day") && d >= 1 && d <= m["per_day"].size()
                   ? num(m["per_day"][d - 1], key)
                   : NAN;
    };
    for (const auto& ra : a.runs) {
        for (const auto& rb : b.runs) {
            if (ra["seed"] == rb["seed"]) v.push_back(day_value(ra) - day_value(rb));
        }
    }
    return stat_of(v);
}

/// The execute.possibility weight a run used (proto JSON leaves out zero values).
double execute_possibility(const json& r) {
    if (!r.contains("weights") || !r["weights"].contains("execute")) return NAN;
    const auto& e = r["weights"]["execute"];
    return e.contains("possibility") ? num(e, "possibility") : 0.0;
}

/// Comma-separated list of a flag's values ("a,b" -> {a, b}).
std::vector<std::string> split_list(const std::string& v) {
    std::vector<std::string> out;
    std::stringstream list(v);
    for (std::string item; std::getline(list, item, ',');) {
        if (!item.empty()) out.push_back(item);
    }
    return out;
}

/// Per-seed differences a - b of `key` (runs matched on the seed: the same workload).
Stat paired(const StrategyRuns& a, const StrategyRuns& b, const char* key, double scale) {
    std::vector<double> d;
    for (const auto& ra : a.runs) {
        for (const auto& rb : b.runs) {
            if (ra["seed"] == rb["seed"]) d.push_back((num(ra["metrics"], key) - num(rb["metrics"], key)) * scale);
        }
    }
    return stat_of(d);
}

int report(const std::map<std::string, std::string>& f) {
    // --results and --timings take one folder/file or several, comma-separated (e.g. one
    // roomwise-eval invocation per seed).
    std::vector<std::filesystem::path> files;
    for (const auto& dir : split_list(f.at("results"))) {
        for (const auto& e : std::filesystem::directory_iterator(dir)) {
            if (e.path().extension() == ".json") files.push_back(e.path());
        }
    }
    std::sort(files.begin(), files.end());
    // Runs whose simulator could not hand the server its workload in time (submissions still
    // queued at the end of the day, roomwise-eval's timings.tsv) did not get the same tasks as
    // the others: left out above --max-unsent (a share of the run's submitted tasks).
    std::map<std::pair<int, std::string>, long> unsent;
    for (const auto& timings : f.count("timings") ? split_list(f.at("timings")) : std::vector<std::string>{}) {
        std::ifstream tin(timings);
        if (!tin) throw std::runtime_error("cannot read timings file " + timings);
        std::string line;
        std::getline(tin, line);  // header
        while (std::getline(tin, line)) {
            std::stringstream row(line);
            std::string seed, strategy, day, wall, not_sent;
            std::getline(row, seed, '\t');
            std::getline(row, strategy, '\t');
            std::getline(row, day, '\t');
            std::getline(row, wall, '\t');
            std::getline(row, not_sent, '\t');
            if (day == "warm-up" || not_sent.empty() || not_sent == "?") continue;
            unsent[{std::stoi(seed), strategy}] += std::stol(not_sent);
        }
    }
    const double max_unsent = f.count("max-unsent") ? std::stod(f.at("max-unsent")) : 0.01;
    std::ostringstream excluded;
    std::vector<json> left_out;
    std::map<std::string, StrategyRuns> by_name;
    for (const auto& p : files) {
        std::ifstream in(p);
        json r = json::parse(in);
        if (!r.contains("seed")) r["seed"] = 1;
        const auto key = std::make_pair(r["seed"].get<int>(), r["strategy"].get<std::string>());
        const double submitted = num(r["metrics"], "execute_submitted");
        if (auto it = unsent.find(key); it != unsent.end()) {
            r["submissions_not_sent"] = it->second;
            if (it->second > max_unsent * submitted) {
                excluded << "| " << key.second << " | " << key.first << " | " << it->second << " | "
                         << fmt(submitted, 0) << " |\n";
                r["left_out"] = true;
                left_out.push_back(std::move(r));
                continue;
            }
        }
        auto& sr = by_name[r["strategy"].get<std::string>()];
        sr.strategy = r["strategy"].get<std::string>();
        sr.runs.push_back(std::move(r));
    }
    std::vector<StrategyRuns> all;
    for (auto& [name, sr] : by_name) all.push_back(std::move(sr));
    std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
        if (strategy_rank(a.strategy) != strategy_rank(b.strategy)) {
            return strategy_rank(a.strategy) < strategy_rank(b.strategy);
        }
        return execute_possibility(a.runs.front()) < execute_possibility(b.runs.front());
    });
    const std::filesystem::path out = f.at("out-dir");
    std::filesystem::create_directories(out);
    std::vector<std::pair<std::string, Stat>> first, distance;
    for (const auto& sr : all) {
        first.push_back({sr.strategy, sr.stat("first_attempt_success")});
        distance.push_back({sr.strategy, sr.stat("distance_per_completed_m")});
    }
    std::ofstream(out / "first_attempt_success.svg")
        << bar_chart(first, "Execute tasks that succeed at the first attempt", 1.0);
    std::ofstream(out / "distance_per_completed.svg")
        << bar_chart(distance, "Fleet distance per completed execute task, m", 0.0);
    std::ofstream(out / "completion_time.svg") << box_chart(all);
    std::ofstream(out / "learning_curve.svg") << learning_chart(all);

    std::ostringstream md;
    md << "Mean ± half-width of the 95 % t-interval over the runs (one run per seed; no interval "
          "with one run).\n\n";
    md << "| strategy | runs | submitted | completed | first-attempt success | failed trips per "
          "completed | completion mean (min) | completion p95 (min) | gather tasks | MAE working "
          "hours (last day) |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& sr : all) {
        md << "| " << sr.strategy << " | " << sr.runs.size() << " | " << fmt(sr.stat("execute_submitted"), 0)
           << " | " << fmt(sr.stat("execute_completed"), 0) << " | " << fmt(sr.stat("first_attempt_success"))
           << " | " << fmt(sr.stat("failed_trips_per_completed"), 2) << " | "
           << fmt(sr.stat("completion_mean_s"), 1, 1 / 60.0) << " | "
           << fmt(sr.stat("completion_p95_s"), 1, 1 / 60.0) << " | " << fmt(sr.stat("gather_tasks"), 0)
           << " | " << fmt(sr.mae_after(sr.days())) << " |\n";
    }
    md << "\n**Energy, distance and time** (fleet totals divided by completed execute tasks; hours "
          "per robot and simulated day)\n\n"
          "| strategy | distance per completed (m) | energy per completed (% battery) | distance on "
          "completed / never-completed execute / gather / charging (km) | driving h | charging h | "
          "gathering h | idle h |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& sr : all) {
        md << "| " << sr.strategy << " | " << fmt(sr.stat("distance_per_completed_m"), 1) << " | "
           << fmt(sr.stat("energy_per_completed_pct"), 2) << " | "
           << fmt(sr.stat("distance_completed_tasks_m").mean / 1000, 2) << " / "
           << fmt(sr.stat("distance_uncompleted_tasks_m").mean / 1000, 2) << " / "
           << fmt(sr.stat("distance_gather_m").mean / 1000, 2) << " / "
           << fmt(sr.stat("distance_charging_m").mean / 1000, 2) << " | "
           << fmt(sr.stat("driving_h_per_robot_day"), 2) << " | "
           << fmt(sr.stat("charging_h_per_robot_day"), 2) << " | "
           << fmt(sr.stat("gathering_h_per_robot_day"), 2) << " | "
           << fmt(sr.stat("idle_h_per_robot_day"), 2) << " |\n";
    }
    // Paired differences: every strategy saw the same workload for a seed.
    const auto find = [&](const std::string& name) -> const StrategyRuns* {
        for (const auto& sr : all) {
            if (sr.strategy == name) return &sr;
        }
        return nullptr;
    };
    const std::pair<const char*, const char*> pairs[] = {
        {"aware", "blind"}, {"aware", "nearest"}, {"oracle", "aware"}, {"oracle", "blind"}};
    std::ostringstream pd;
    for (const auto& [a, b] : pairs) {
        const auto* ra = find(a);
        const auto* rb = find(b);
        if (!ra || !rb) continue;
        pd << "| " << a << " − " << b << " | " << fmt(paired(*ra, *rb, "first_attempt_success", 1))
           << " | " << fmt(paired(*ra, *rb, "failed_trips_per_completed", 1), 2) << " | "
           << fmt(paired(*ra, *rb, "completion_mean_s", 1 / 60.0), 1) << " | "
           << fmt(paired(*ra, *rb, "execute_completed", 1), 0) << " | "
           << fmt(paired(*ra, *rb, "distance_per_completed_m", 1), 1) << " |\n";
    }
    if (!pd.str().empty()) {
        md << "\n**Paired differences** (per seed, the same workload and door schedule for both; mean "
              "± 95 % t-interval; an interval that excludes 0 is a difference beyond the run-to-run "
              "noise)\n\n| difference | first-attempt success | failed trips per completed | "
              "completion mean (min) | completed | distance per completed (m) |\n"
              "|---|---|---|---|---|---|\n"
           << pd.str();
    }
    std::size_t days = 0;
    for (const auto& sr : all) days = std::max(days, sr.days());
    md << "\n**Learning curve**: MAE of the learned open possibilities against the truth, working "
          "hours of working days, after each day (day 0: the prior)\n\n| day |";
    for (const auto& sr : all) md << " " << sr.strategy << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < all.size(); ++i) md << "---|";
    md << "\n";
    for (std::size_t d = 0; d <= days; ++d) {
        md << "| " << d << " |";
        for (const auto& sr : all) md << " " << fmt(sr.mae_after(d)) << " |";
        md << "\n";
    }
    if (days >= 2) {
        // Day by day: each day's tasks by the day they were submitted; the MAE of the day's own
        // weekday slots after it (with --same-weekday every day is the same weekday, so day d
        // allocates with d - 1 earlier days of history for its slots).
        md << "\n**Day by day**: first-attempt success of the execute tasks submitted that day, and "
              "the MAE of the learned possibilities of that day's weekday (working hours) after "
              "the day; day 0: the prior\n\n| day | weekday |";
        for (const auto& sr : all) md << " " << sr.strategy << " first-attempt |";
        for (const auto& sr : all) md << " " << sr.strategy << " MAE |";
        md << "\n|---|---|";
        for (std::size_t i = 0; i < 2 * all.size(); ++i) md << "---|";
        md << "\n| 0 | |";
        for (std::size_t i = 0; i < all.size(); ++i) md << " |";
        for (const auto& sr : all) md << " " << fmt(sr.day_stat(1, "mae_prior_day_weekday")) << " |";
        md << "\n";
        for (std::size_t d = 1; d <= days; ++d) {
            const auto wd = all.empty() ? Stat{} : all.front().day_stat(d, "weekday");
            static const char* kDays[] = {"", "Mon", "Tue", "Wed", "Thu", "Fri", "Sat", "Sun"};
            md << "| " << d << " | "
               << (wd.n && wd.mean >= 1 && wd.mean <= 7 && !(std::isfinite(wd.half) && wd.half > 0)
                       ? kDays[static_cast<int>(wd.mean)]
                       : "?")
               << " |";
            for (const auto& sr : all) md << " " << fmt(sr.day_stat(d, "first_attempt_success")) << " |";
            for (const auto& sr : all) md << " " << fmt(sr.day_stat(d, "mae_day_weekday")) << " |";
            md << "\n";
        }
        std::ostringstream dd;
        for (const auto& [a, b] : pairs) {
            const auto* ra = find(a);
            const auto* rb = find(b);
            if (!ra || !rb) continue;
            dd << "| " << a << " − " << b << " |";
            for (std::size_t d = 1; d <= days; ++d) {
                dd << " " << fmt(paired_day(*ra, *rb, d, "first_attempt_success")) << " |";
            }
            for (std::size_t d = 1; d <= days; ++d) {
                dd << " " << fmt(paired_day(*ra, *rb, d, "failed_trips_per_completed"), 2) << " |";
            }
            dd << "\n";
        }
        if (!dd.str().empty()) {
            md << "\n**Paired differences day by day** (per seed; does the gap grow as the model "
                  "learns?)\n\n| difference |";
            for (std::size_t d = 1; d <= days; ++d) md << " first-attempt day " << d << " |";
            for (std::size_t d = 1; d <= days; ++d) md << " failed trips per completed day " << d << " |";
            md << "\n|---|";
            for (std::size_t d = 0; d < 2 * days; ++d) md << "---|";
            md << "\n" << dd.str();
        }
    }
    // Weight sweep: every strategy ranked by first-attempt success, with its execute.possibility
    // weight, so a user can pick the weight for a building.
    const bool sweep = std::any_of(all.begin(), all.end(),
                                   [](const auto& sr) { return sr.strategy.rfind("sweep-p", 0) == 0; });
    if (sweep) {
        std::vector<const StrategyRuns*> ranked;
        for (const auto& sr : all) ranked.push_back(&sr);
        std::stable_sort(ranked.begin(), ranked.end(), [](const auto* a, const auto* b) {
            return a->stat("first_attempt_success").mean > b->stat("first_attempt_success").mean;
        });
        md << "\n**Weight sweep**, ranked by first-attempt success (mean over the runs; the other "
              "columns to weigh it against)\n\n| rank | strategy | execute.possibility | gather | "
              "runs | first-attempt success | failed trips per completed | completed | completion "
              "mean (min) | distance per completed (m) |\n|---|---|---|---|---|---|---|---|---|---|\n";
        int rank = 0;
        for (const auto* sr : ranked) {
            const auto& w = sr->runs.front()["weights"];
            const bool gather = w.contains("thresholds") && w["thresholds"].contains("gatherEnabled") &&
                                w["thresholds"]["gatherEnabled"].is_boolean() &&
                                w["thresholds"]["gatherEnabled"].get<bool>();
            md << "| " << ++rank << " | " << sr->strategy << " | "
               << fmt(execute_possibility(sr->runs.front()), 1) << " | " << (gather ? "on" : "off")
               << " | " << sr->runs.size() << " | " << fmt(sr->stat("first_attempt_success")) << " | "
               << fmt(sr->stat("failed_trips_per_completed"), 2) << " | "
               << fmt(sr->stat("execute_completed"), 0) << " | "
               << fmt(sr->stat("completion_mean_s"), 1, 1 / 60.0) << " | "
               << fmt(sr->stat("distance_per_completed_m"), 1) << " |\n";
        }
    }
    md << "\n**Runs**\n\n| strategy | seed | submitted | completed | first-attempt success | failed "
          "trips per completed | completion mean (min) | distance per completed (m) | submissions "
          "not sent | exe_rs id |\n|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<json> listed;
    for (const auto& sr : all) listed.insert(listed.end(), sr.runs.begin(), sr.runs.end());
    listed.insert(listed.end(), left_out.begin(), left_out.end());
    {
        for (const auto& r : listed) {
            const auto& m = r["metrics"];
            const std::string name = r["strategy"].get<std::string>() +
                                     (r.contains("left_out") ? " (left out)" : "");
            md << "| " << name << " | " << r["seed"] << " | " << m["execute_submitted"] << " | "
               << m["execute_completed"] << " | "
               << fmt(num(m, "first_attempt_success")) << " | " << fmt(num(m, "failed_trips_per_completed"), 2)
               << " | " << fmt(num(m, "completion_mean_s") / 60, 1) << " | "
               << fmt(num(m, "distance_per_completed_m"), 1) << " | "
               << (r.contains("submissions_not_sent") ? r["submissions_not_sent"].dump() : "?") << " | "
               << (r.contains("exe_rs_id") ? r["exe_rs_id"].dump() : "-") << " |\n";
        }
    }
    if (!excluded.str().empty()) {
        md << "\n**Runs left out**: the server fell behind the clock (more than "
           << fmt(100 * max_unsent, 0)
           << " % of the run's tasks were still queued in the simulator when the day ended), so the "
              "run did not get the same workload as the others\n\n| strategy | seed | "
              "submissions not sent | tasks submitted |\n|---|---|---|---|\n"
           << excluded.str();
    }
    std::ofstream(out / "results.md") << md.str();
    std::cout << md.str();
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: roomwise-eval-metrics learning|collect|report --flag value ...\n";
        return 2;
    }
    const std::string cmd = argv[1];
    const auto f = parse_flags(argc, argv, 2);
    try {
        if (cmd == "learning") {
            std::cout << learning(f).dump() << "\n";
            return 0;
        }
        if (cmd == "collect") {
            const auto r = collect(f);
            std::ofstream(f.at("out")) << r.dump(2) << "\n";
            std::cout << r["strategy"].get<std::string>() << ": " << r["metrics"].dump() << "\n";
            return 0;
        }
        if (cmd == "report") return report(f);
    } catch (const std::out_of_range& e) {
        std::cerr << "roomwise-eval-metrics " << cmd << ": a required flag is missing\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "roomwise-eval-metrics " << cmd << ": " << e.what() << "\n";
        return 1;
    }
    std::cerr << "unknown command " << cmd << "\n";
    return 2;
}
