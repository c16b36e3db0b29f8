// roomwise-eval-metrics: the measuring half of the evaluation (scripts/roomwise-eval runs the
// real fleet per strategy and calls this).
//
//   roomwise-eval-metrics learning --server ADDR --truth CSV --day N >> mae.jsonl
//       one line: the active model's mean absolute error against the truth (the predictor's
//       ListDoorPredictions with --predictor other than table, else the learned table).
//   roomwise-eval-metrics collect --server ADDR --db URL --strategy NAME --seed S --robots N
//       --hours H --days D --day-starts T1,T2,.. --day-hours H --building FILE
//       --mae-log mae.jsonl --mode real [--predictor NAME] [--dispatch-policy P] --out result.json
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
#include "eval_results/run_results.hpp"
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

namespace eval = roomwise::eval;

/// The active model's open probability per (door, ISO weekday, hour) from ListDoorPredictions:
/// each slot at the middle of its next occurrence after the server's (simulated) clock, so a
/// model that uses the latest measurement is asked about the slot it will meet next. Also the
/// model's name ("table", "oracle" or the predictor's).
std::map<std::tuple<int, int, int>, double> active_predictions(v1::EnvironmentService::Stub& env,
                                                               std::string& model) {
    std::map<std::tuple<int, int, int>, double> out;
    for (int weekday = 1; weekday <= 7; ++weekday) {
        v1::ListDoorPredictionsRequest req;
        req.set_weekday(weekday);
        v1::ListDoorPredictionsResponse resp;
        auto c = ctx();
        auto st = env.ListDoorPredictions(c.get(), req, &resp);
        if (!st.ok()) throw std::runtime_error("ListDoorPredictions: " + st.error_message());
        model = resp.model();
        for (const auto& d : resp.doors()) {
            for (const auto& h : d.hours()) out[{d.door_id(), h.weekday(), h.hour()}] = h.p_open();
        }
    }
    return out;
}

json learning(const std::map<std::string, std::string>& f) {
    auto ch = grpc::CreateChannel(f.at("server"), grpc::InsecureChannelCredentials());
    auto env = v1::EnvironmentService::NewStub(ch);
    const auto truth = eval::read_truth_csv(f.at("truth"));
    v1::ListOpenPossibilitiesResponse resp;
    auto c = ctx();
    auto st = env->ListOpenPossibilities(c.get(), {}, &resp);
    if (!st.ok()) throw std::runtime_error("ListOpenPossibilities: " + st.error_message());
    // The table's rows give each slot its prior and its measurement count; the possibility is
    // the active model's. With --predictor table (or --oracle, whose allocator reads the truth)
    // it stays the learned table's, exactly as before.
    std::string model;
    const auto predicted = active_predictions(*env, model);
    const bool table = model == "table" || model == "oracle";
    std::vector<eval::PossibilitySlot> slots;
    for (const auto& row : resp.possibilities()) {
        eval::PossibilitySlot slot{row.door_id(), row.weekday(),
                                   std::atoi(row.start_time().substr(0, 2).c_str()),
                                   row.possibility(), row.init_possibility(),
                                   static_cast<long>(row.total())};
        if (!table) {
            const auto it = predicted.find({slot.door_id, slot.weekday, slot.hour});
            if (it == predicted.end()) {
                throw std::runtime_error(absl::StrCat("ListDoorPredictions has no prediction for door ",
                                                      slot.door_id, " weekday ", slot.weekday,
                                                      " hour ", slot.hour));
            }
            slot.possibility = it->second;
        }
        slots.push_back(slot);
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
    if (t.has_deadline()) r.deadline_s = seconds_of(t.deadline());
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
    if (f.count("predictor")) run.predictor = f.at("predictor");
    if (f.count("dispatch-policy")) run.dispatch_policy = f.at("dispatch-policy");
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
                 "days",   "day-starts", "day-hours", "building", "mae-log", "mode", "out",
                 "predictor", "dispatch-policy"};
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
