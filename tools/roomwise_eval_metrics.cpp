// roomwise-eval-metrics: the measuring half of the evaluation (scripts/roomwise-eval runs the
// real fleet per strategy and calls this).
//
//   roomwise-eval-metrics learning --server ADDR --truth CSV --day N >> mae.jsonl
//       one line: the learned open possibilities' mean absolute error against the truth.
//   roomwise-eval-metrics collect --server ADDR --db URL --strategy NAME --robots N
//       --hours H --mae-log mae.jsonl --mode real --out result.json
//       metrics of one strategy's run from the tasks table, stored in exe_rs and in result.json.
//   roomwise-eval-metrics report --results DIR --out-dir docs/evaluation
//       the Markdown table and SVG plots comparing the strategies.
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
    long n = 0, n_w = 0;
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
        }
    }
    return {{"day", std::stoi(f.count("day") ? f.at("day") : "0")},
            {"mae_all_slots", n ? sum / n : NAN},
            {"mae_working_hours", n_w ? sum_w / n_w : NAN},
            {"mae_prior_working_hours", n_w ? sum_prior_w / n_w : NAN}};
}

json collect(const std::map<std::string, std::string>& f) {
    auto ch = grpc::CreateChannel(f.at("server"), grpc::InsecureChannelCredentials());
    auto tasks_stub = v1::TaskService::NewStub(ch);
    auto weights_stub = v1::WeightsService::NewStub(ch);
    const auto tasks = all_tasks(*tasks_stub);

    long submitted = 0, completed = 0, attempted = 0, first_attempt = 0, failed_trips = 0;
    long gather_done = 0, charging_done = 0;
    double charging_s = 0, gathering_s = 0;
    std::vector<double> completion_s;
    std::map<std::string, std::vector<std::pair<double, double>>> busy;  // per robot intervals
    double first_created = INFINITY, last_finish = -INFINITY;
    for (const auto& t : tasks) {
        const bool done = t.status() == v1::TASK_STATUS_RAN_TO_COMPLETION;
        const double start = seconds_of(t.start_time()), finish = seconds_of(t.finish_time());
        if (done && t.has_start_time()) busy[t.robot_id()].push_back({start, finish});
        if (done) last_finish = std::max(last_finish, finish);
        if (t.type() == v1::TASK_TYPE_EXECUTE) {
            ++submitted;
            first_created = std::min(first_created, seconds_of(t.created_at()));
            failed_trips += t.attempts();
            if (done || t.attempts() > 0) ++attempted;
            if (done) {
                ++completed;
                if (t.attempts() == 0) ++first_attempt;
                completion_s.push_back(finish - seconds_of(t.created_at()));
            }
        } else if (done && t.type() == v1::TASK_TYPE_CHARGING) {
            ++charging_done;
            charging_s += finish - start;
        } else if (done && t.type() == v1::TASK_TYPE_GATHER_ENVIRONMENT_INFO) {
            ++gather_done;
            gathering_s += finish - start;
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
    json metrics = {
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
        {"idle_share", std::max(0.0, 1.0 - busy_s / robot_s)},
        {"learning_curve", curve},
    };
    v1::Weights w;
    {
        auto c = ctx();
        weights_stub->GetWeights(c.get(), {}, &w);
    }
    std::string weights_json;
    google::protobuf::util::MessageToJsonString(w, &weights_json);
    json result = {{"strategy", f.at("strategy")},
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

// ---- report ----------------------------------------------------------------------------------

std::string fmt(double v, int digits = 3) {
    if (!std::isfinite(v)) return "n/a";
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

const char* kColours[] = {"#2b8a3e", "#c92a2a", "#1971c2", "#e67700", "#862e9c", "#495057"};

std::string bar_chart(const std::vector<std::pair<std::string, double>>& bars, const std::string& title,
                      double max_value, const std::string& unit) {
    const int w = 560, h = 300, left = 60, bottom = 250, top = 40;
    std::ostringstream s;
    s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << w / 2 << "' y='20' text-anchor='middle' font-size='14'>" << title << "</text>\n";
    const double scale = max_value > 0 ? (bottom - top) / max_value : 0;
    for (int i = 0; i <= 4; ++i) {
        const double v = max_value * i / 4;
        const double y = bottom - v * scale;
        s << "<line x1='" << left << "' x2='" << w - 20 << "' y1='" << y << "' y2='" << y
          << "' stroke='#ddd'/><text x='" << left - 5 << "' y='" << y + 4 << "' text-anchor='end'>"
          << fmt(v, 2) << unit << "</text>\n";
    }
    const double slot = double(w - left - 20) / std::max<std::size_t>(1, bars.size());
    for (std::size_t i = 0; i < bars.size(); ++i) {
        const double v = std::isfinite(bars[i].second) ? bars[i].second : 0;
        const double x = left + i * slot + slot * 0.15, bw = slot * 0.7;
        s << "<rect x='" << x << "' y='" << bottom - v * scale << "' width='" << bw << "' height='"
          << v * scale << "' fill='" << kColours[i % 6] << "'/>\n"
          << "<text x='" << x + bw / 2 << "' y='" << bottom - v * scale - 4 << "' text-anchor='middle'>"
          << fmt(bars[i].second, 2) << "</text>\n"
          << "<text x='" << x + bw / 2 << "' y='" << bottom + 16 << "' text-anchor='middle'>"
          << bars[i].first << "</text>\n";
    }
    s << "</svg>\n";
    return s.str();
}

std::string box_chart(const std::vector<json>& results) {
    const int w = 560, h = 300, left = 60, bottom = 250, top = 40;
    double max_v = 0;
    for (const auto& r : results) {
        const double v = r["metrics"]["completion_p95_s"].is_number() ? r["metrics"]["completion_p95_s"].get<double>() : 0;
        if (std::isfinite(v)) max_v = std::max(max_v, v / 60);
    }
    if (max_v <= 0) max_v = 1;
    const double scale = (bottom - top) / max_v;
    std::ostringstream s;
    s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << w / 2 << "' y='20' text-anchor='middle' font-size='14'>Completion time from "
      << "submission, simulated minutes (p25-p75 box, median line, p95 whisker)</text>\n";
    for (int i = 0; i <= 4; ++i) {
        const double v = max_v * i / 4, y = bottom - v * scale;
        s << "<line x1='" << left << "' x2='" << w - 20 << "' y1='" << y << "' y2='" << y
          << "' stroke='#ddd'/><text x='" << left - 5 << "' y='" << y + 4 << "' text-anchor='end'>"
          << fmt(v, 0) << "</text>\n";
    }
    const double slot = double(w - left - 20) / std::max<std::size_t>(1, results.size());
    for (std::size_t i = 0; i < results.size(); ++i) {
        const auto& m = results[i]["metrics"];
        auto get = [&](const char* k) {
            return m[k].is_number() ? m[k].get<double>() / 60 : 0.0;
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
          << "<text x='" << cx << "' y='" << bottom + 16 << "' text-anchor='middle'>"
          << results[i]["strategy"].get<std::string>() << "</text>\n";
    }
    s << "</svg>\n";
    return s.str();
}

std::string learning_chart(const std::vector<json>& results) {
    const int w = 560, h = 300, left = 60, bottom = 250, top = 40, right = 140;
    std::size_t days = 1;
    for (const auto& r : results) days = std::max(days, r["metrics"]["learning_curve"].size());
    const double max_v = 0.5, scale = (bottom - top) / max_v;
    const double dx = double(w - left - right) / std::max<std::size_t>(1, days);
    std::ostringstream s;
    s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << (w - right) / 2 + left / 2 << "' y='20' text-anchor='middle' font-size='14'>"
      << "Learned vs true open possibility, MAE (working hours)</text>\n";
    for (int i = 0; i <= 5; ++i) {
        const double v = max_v * i / 5, y = bottom - v * scale;
        s << "<line x1='" << left << "' x2='" << w - right << "' y1='" << y << "' y2='" << y
          << "' stroke='#ddd'/><text x='" << left - 5 << "' y='" << y + 4 << "' text-anchor='end'>"
          << fmt(v, 1) << "</text>\n";
    }
    for (std::size_t d = 0; d <= days; ++d) {
        s << "<text x='" << left + d * dx << "' y='" << bottom + 16 << "' text-anchor='middle'>"
          << (d == 0 ? std::string("start") : "day " + std::to_string(d)) << "</text>\n";
    }
    for (std::size_t i = 0; i < results.size(); ++i) {
        const auto& curve = results[i]["metrics"]["learning_curve"];
        std::ostringstream pts;
        if (!curve.empty() && curve[0]["mae_prior_working_hours"].is_number()) {
            pts << left << "," << bottom - curve[0]["mae_prior_working_hours"].get<double>() * scale << " ";
        }
        for (std::size_t d = 0; d < curve.size(); ++d) {
            if (!curve[d]["mae_working_hours"].is_number()) continue;
            pts << left + (d + 1) * dx << "," << bottom - curve[d]["mae_working_hours"].get<double>() * scale
                << " ";
        }
        s << "<polyline fill='none' stroke-width='2' stroke='" << kColours[i % 6] << "' points='"
          << pts.str() << "'/>\n<text x='" << w - right + 10 << "' y='" << top + 16 * i
          << "' fill='" << kColours[i % 6] << "'>" << results[i]["strategy"].get<std::string>()
          << "</text>\n";
    }
    s << "</svg>\n";
    return s.str();
}

int report(const std::map<std::string, std::string>& f) {
    std::vector<json> results;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(f.at("results"))) {
        if (e.path().extension() == ".json") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& p : files) {
        std::ifstream in(p);
        results.push_back(json::parse(in));
    }
    const std::filesystem::path out = f.at("out-dir");
    std::filesystem::create_directories(out);
    std::vector<std::pair<std::string, double>> first;
    for (const auto& r : results) {
        first.push_back({r["strategy"], r["metrics"]["first_attempt_success"].is_number()
                                            ? r["metrics"]["first_attempt_success"].get<double>()
                                            : NAN});
    }
    std::ofstream(out / "first_attempt_success.svg")
        << bar_chart(first, "Execute tasks that succeed at the first attempt", 1.0, "");
    std::ofstream(out / "completion_time.svg") << box_chart(results);
    std::ofstream(out / "learning_curve.svg") << learning_chart(results);

    std::ostringstream md;
    md << "| strategy | submitted | completed | first-attempt success | failed trips | failed trips "
          "per completed | completion mean / p95 (min) | charging / gathering / idle share | "
          "gather tasks | MAE working hours (last day) |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : results) {
        const auto& m = r["metrics"];
        auto d = [&](const char* k) { return m[k].is_number() ? m[k].get<double>() : NAN; };
        double last_mae = NAN;
        if (!m["learning_curve"].empty() && m["learning_curve"].back()["mae_working_hours"].is_number()) {
            last_mae = m["learning_curve"].back()["mae_working_hours"].get<double>();
        }
        md << "| " << r["strategy"].get<std::string>() << " | " << m["execute_submitted"] << " | "
           << m["execute_completed"] << " | " << fmt(d("first_attempt_success")) << " | "
           << m["failed_trips"] << " | " << fmt(d("failed_trips_per_completed"), 2) << " | "
           << fmt(d("completion_mean_s") / 60, 1) << " / " << fmt(d("completion_p95_s") / 60, 1)
           << " | " << fmt(d("charging_share"), 2) << " / " << fmt(d("gathering_share"), 2) << " / "
           << fmt(d("idle_share"), 2) << " | " << m["gather_tasks"] << " | " << fmt(last_mae)
           << " |\n";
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
