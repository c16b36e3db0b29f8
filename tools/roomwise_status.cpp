// roomwise-status: one progress line about a running fleet, from the public gRPC API:
// simulated time, tasks by status, robots charging, measurements, and (given the simulator's
// ground-truth CSV) the mean absolute error of the learned open possibilities.
#include <grpcpp/grpcpp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "common/flags.hpp"
#include "common/proto_convert.hpp"
#include "domain/clock.hpp"
#include "eval_results/run_results.hpp"
#include "roomwise/v1/environment.grpc.pb.h"
#include "roomwise/v1/tasks.grpc.pb.h"

namespace v1 = roomwise::v1;

int main(int argc, char** argv) {
    std::string server = "127.0.0.1:50051";
    std::string truth_path;
    roomwise::common::FlagParser parser("roomwise-status",
                                        roomwise::common::FlagParser::Environment::kIgnore);
    parser.add("server", &server, "server gRPC address");
    parser.add("truth", &truth_path, "simulator ground-truth CSV: adds the possibilities' error");
    if (auto s = parser.parse(argc, argv); !s.ok()) {
        std::cerr << "roomwise-status: " << s.message() << "\n";
        return 2;
    }
    if (parser.help_requested()) {
        std::cout << parser.usage();
        return 0;
    }
    auto channel = grpc::CreateChannel(server, grpc::InsecureChannelCredentials());
    auto tasks = v1::TaskService::NewStub(channel);
    auto env = v1::EnvironmentService::NewStub(channel);
    auto deadline = [] { return std::chrono::system_clock::now() + std::chrono::seconds(5); };

    grpc::ClientContext cctx;
    cctx.set_deadline(deadline());
    v1::ClockInfo clock;
    if (!env->GetClock(&cctx, v1::GetClockRequest{}, &clock).ok()) {
        std::cout << "status: server not reachable at " << server << "\n";
        return 1;
    }
    roomwise::domain::ScaledClock server_clock;
    roomwise::common::apply_clock_info(clock, server_clock);
    std::time_t st = std::chrono::system_clock::to_time_t(server_clock.now());
    char when[64];
    std::strftime(when, sizeof when, "%a %Y-%m-%d %H:%M", std::gmtime(&st));

    std::map<int, long> by_status;
    long execute_done = 0, failed_attempts = 0, gather_done = 0, charging_done = 0;
    std::string token;
    do {
        grpc::ClientContext ctx;
        ctx.set_deadline(deadline());
        v1::ListTasksRequest req;
        req.set_page_size(1000);
        req.set_page_token(token);
        v1::ListTasksResponse resp;
        if (!tasks->ListTasks(&ctx, req, &resp).ok()) break;
        for (const auto& t : resp.tasks()) {
            if (t.type() == v1::TASK_TYPE_EXECUTE) {
                ++by_status[t.status()];
                failed_attempts += t.attempts();
                if (t.status() == v1::TASK_STATUS_RAN_TO_COMPLETION) ++execute_done;
            } else if (t.status() == v1::TASK_STATUS_RAN_TO_COMPLETION) {
                (t.type() == v1::TASK_TYPE_CHARGING ? charging_done : gather_done)++;
            }
        }
        token = resp.next_page_token();
    } while (!token.empty());

    long charging = 0;
    {
        grpc::ClientContext ctx;
        ctx.set_deadline(deadline());
        v1::ListChargingStationsResponse resp;
        if (env->ListChargingStations(&ctx, {}, &resp).ok()) {
            for (const auto& s : resp.stations()) {
                if (s.status() == v1::STATION_STATUS_CHARGING) ++charging;
            }
        }
    }
    long measurements = 0;
    double mae_all = NAN, mae_measured = NAN, mae_prior = NAN;
    {
        grpc::ClientContext ctx;
        ctx.set_deadline(deadline());
        v1::ListOpenPossibilitiesResponse resp;
        if (env->ListOpenPossibilities(&ctx, {}, &resp).ok()) {
            const auto truth = roomwise::eval::read_truth_csv(truth_path);
            double sum_all = 0, sum_meas = 0, sum_prior = 0;
            long n_all = 0, n_meas = 0;
            for (const auto& row : resp.possibilities()) {
                measurements += row.total();
                const int hour = std::atoi(row.start_time().substr(0, 2).c_str());
                auto it = truth.find({row.door_id(), row.weekday(), hour});
                if (it == truth.end()) continue;
                const double err = std::abs(row.possibility() - it->second);
                sum_all += err;
                ++n_all;
                if (row.total() > 0) {
                    sum_meas += err;
                    sum_prior += std::abs(row.init_possibility() - it->second);
                    ++n_meas;
                }
            }
            if (n_all) mae_all = sum_all / n_all;
            if (n_meas) {
                mae_measured = sum_meas / n_meas;
                mae_prior = sum_prior / n_meas;
            }
        }
    }
    std::printf(
        "[%s] execute: %ld done, %ld pending, %ld running, %ld canceled, %ld failed attempts | "
        "gather %ld, charging %ld done | %ld charging now | %ld measurements | "
        "learned-vs-true MAE %.3f (measured slots %.3f, their prior %.3f)\n",
        when, execute_done, by_status[v1::TASK_STATUS_PENDING], by_status[v1::TASK_STATUS_RUNNING],
        by_status[v1::TASK_STATUS_CANCELED], failed_attempts, gather_done, charging_done, charging,
        measurements, mae_all, mae_measured, mae_prior);
    return 0;
}
