// roomwise-sim: door sensors, charging-station nodes and an optional workload, see
// docs/simulator.md.

#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include "common/backoff.hpp"
#include "common/flags.hpp"
#include "common/proto_convert.hpp"
#include "common/server_connection.hpp"
#include "common/shutdown.hpp"
#include "roomwise/v1/environment.grpc.pb.h"
#include "roomwise/v1/tasks.grpc.pb.h"
#include "simulator/door_schedule.hpp"
#include "simulator/door_simulator.hpp"
#include "simulator/ground_truth.hpp"
#include "simulator/sim_services.hpp"
#include "simulator/submission_queue.hpp"
#include "simulator/workload.hpp"
#include "spdlog/spdlog.h"

namespace {

namespace v1 = roomwise::v1;
using namespace roomwise;

struct SimFlags {
    std::string server = "127.0.0.1:50051";
    std::string listen = "127.0.0.1:50061";
    std::string schedule = "simulator/worlds/office/door_schedule.yaml";
    std::string truth_out;
    int seed = 1;
    double charge_rate = 100.0 / 1800.0;
    int broadcast_ms = 500;
    double workload_rate = 0.0;
    double deadline_fraction = 0.0;
    double deadline_min = 30.0;
    bool workload_from_epoch = false;
    double chain_fraction = 0.2;
    double room_fraction = 0.7;
    int tick = 50;
    std::string log_level = "info";
};

std::chrono::system_clock::time_point deadline(int seconds) {
    return std::chrono::system_clock::now() + std::chrono::seconds(seconds);
}

template <typename Call>
bool retry_until_up(const char* what, const std::string& address, Call call) {
    common::Backoff backoff(std::chrono::milliseconds(200), std::chrono::milliseconds(5000), 11);
    bool warned = false;
    while (!common::Shutdown::requested()) {
        const grpc::Status s = call();
        if (s.ok()) return true;
        if (!warned) {
            spdlog::warn("{}: waiting for the server at {} ({})", what, address, s.error_message());
            warned = true;
        }
        common::Shutdown::wait_for(backoff.next());
    }
    return false;
}

void write_truth(const std::string& path, const sim::DoorSchedule& schedule, const domain::Building& b) {
    std::ofstream out(path);
    out << "door_id,room_id,room_kind,weekday,hour,open_probability\n";
    for (const auto& r : sim::ground_truth(schedule, b)) {
        out << r.door_id << ',' << r.room_id << ',' << r.room_kind << ',' << r.iso_weekday << ','
            << r.hour << ',' << r.open_probability << '\n';
    }
    if (!out) spdlog::error("could not write the ground truth to {}", path);
}

void submit(v1::TaskService::Stub& tasks, const sim::Submission& s) {
    grpc::ClientContext ctx;
    ctx.set_deadline(deadline(5));
    grpc::Status status;
    if (s.points.size() == 1) {
        v1::SubmitTaskRequest req;
        *req.mutable_target() = common::to_proto(s.points[0]);
        req.set_priority(s.priority);
        req.set_description("roomwise-sim workload");
        if (s.deadline) *req.mutable_deadline() = common::to_proto(*s.deadline);
        v1::Task t;
        status = tasks.SubmitTask(&ctx, req, &t);
        if (status.ok()) {
            spdlog::info("workload: submitted task(s) [{}] at ({:.2f}, {:.2f})", t.id(), s.points[0].x_m,
                         s.points[0].y_m);
        }
    } else {
        v1::SubmitChainRequest req;
        for (const auto& p : s.points) *req.add_points() = common::to_proto(p);
        req.set_priority(s.priority);
        req.set_description("roomwise-sim workload chain");
        if (s.deadline) *req.mutable_deadline() = common::to_proto(*s.deadline);
        v1::SubmitChainResponse r;
        status = tasks.SubmitChain(&ctx, req, &r);
        if (status.ok()) {
            std::string ids;
            for (const auto& t : r.tasks()) ids += (ids.empty() ? "" : " ") + std::to_string(t.id());
            spdlog::info("workload: submitted task(s) [{}] (a chain)", ids);
        }
    }
    if (status.error_code() == grpc::StatusCode::INVALID_ARGUMENT) {
        spdlog::info("workload: server refused a submission, skipped: {}", status.error_message());
    } else if (!status.ok()) {
        spdlog::warn("workload: submission failed: {}", status.error_message());
    }
}

}  // namespace

int main(int argc, char** argv) {
    SimFlags f;
    common::FlagParser parser("roomwise-sim");
    parser.add("server", &f.server, "server gRPC address (building, clock, station updates, tasks)");
    parser.add("listen", &f.listen, "address to serve DoorSensors and ChargingStations on");
    parser.add("schedule", &f.schedule, "door schedule YAML (ground truth)");
    parser.add("truth-out", &f.truth_out, "write the ground-truth open probabilities as CSV here");
    parser.add("seed", &f.seed, "random seed (doors and workload)");
    parser.add("charge-rate", &f.charge_rate, "charging speed, percent per simulated second");
    parser.add("broadcast-ms", &f.broadcast_ms, "door broadcast period, wall ms");
    parser.add("workload-rate", &f.workload_rate, "execute tasks submitted per simulated hour (0: none)");
    parser.add("chain-fraction", &f.chain_fraction, "share of submissions that are chains");
    parser.add("room-fraction", &f.room_fraction,
               "share of task points in rooms, the rest in the corridor (0: no task waits for a door)");
    parser.add("deadline-fraction", &f.deadline_fraction,
               "share of submissions given a deadline (0: none; docs/api.md)");
    parser.add("deadline-min", &f.deadline_min, "minutes from a submission's arrival to its deadline");
    parser.add("workload-from-epoch", &f.workload_from_epoch,
               "count workload arrivals from the clock's epoch (same tasks whatever the start-up delay)");
    parser.add("tick", &f.tick, "simulation step, wall ms");
    parser.add("log-level", &f.log_level, "trace, debug, info, warn, error");
    common::ServerConnection connection;  // the sim needs an operator token when auth is on
    common::add_connection_flags(parser, &connection);
    if (auto s = parser.parse(argc, argv); !s.ok()) {
        std::cerr << "roomwise-sim: " << s.message() << "\n";
        return 2;
    }
    if (parser.help_requested()) {
        std::cout << parser.usage();
        return 0;
    }
    if (!(f.charge_rate > 0) || f.broadcast_ms < 1 || f.tick < 1 || f.workload_rate < 0 ||
        f.chain_fraction < 0 || f.chain_fraction > 1 || f.room_fraction < 0 || f.room_fraction > 1 ||
        f.deadline_fraction < 0 || f.deadline_fraction > 1 || !(f.deadline_min > 0)) {
        std::cerr << "roomwise-sim: need --charge-rate > 0 (got " << f.charge_rate << "), --broadcast-ms >= 1 ("
                  << f.broadcast_ms << "), --tick >= 1 (" << f.tick << "), --workload-rate >= 0 ("
                  << f.workload_rate << "), --chain-fraction in [0, 1] (" << f.chain_fraction
                  << "), --room-fraction in [0, 1] (" << f.room_fraction
                  << "), --deadline-fraction in [0, 1] (" << f.deadline_fraction
                  << "), --deadline-min > 0 (" << f.deadline_min << ")\n";
        return 2;
    }
    spdlog::set_level(spdlog::level::from_str(f.log_level));

    std::ifstream schedule_file(f.schedule);
    if (!schedule_file) {
        std::cerr << "roomwise-sim: cannot read the door schedule " << f.schedule << "\n";
        return 2;
    }
    std::stringstream text;
    text << schedule_file.rdbuf();
    auto schedule = sim::DoorSchedule::parse(text.str());
    if (!schedule.ok()) {
        std::cerr << "roomwise-sim: " << f.schedule << ": " << schedule.status().message() << "\n";
        return 2;
    }
    common::Shutdown::install_signal_handlers();

    auto server_channel = common::make_server_channel(f.server, connection);
    if (!server_channel.ok()) {
        std::cerr << "roomwise-sim: " << server_channel.status().message() << "\n";
        return 2;
    }
    auto channel = *server_channel;
    auto env = v1::EnvironmentService::NewStub(channel);
    auto tasks = v1::TaskService::NewStub(channel);

    v1::Building building_msg;
    if (!retry_until_up("GetBuilding", f.server, [&] {
            grpc::ClientContext ctx;
            ctx.set_deadline(deadline(10));
            return env->GetBuilding(&ctx, v1::GetBuildingRequest{}, &building_msg);
        })) {
        return 0;
    }
    auto building_map = common::from_proto(building_msg);
    if (!building_map.ok()) {
        spdlog::error("the server's building is unusable: {}", std::string(building_map.status().message()));
        return 1;
    }
    const domain::Building& building = building_map->building;
    domain::ScaledClock clock;  // real time until the server's ClockInfo arrives
    auto fetch_clock = [&] {
        grpc::ClientContext ctx;
        ctx.set_deadline(deadline(5));
        v1::ClockInfo info;
        auto s = env->GetClock(&ctx, v1::GetClockRequest{}, &info);
        if (s.ok()) common::apply_clock_info(info, clock);
        return s;
    };
    if (!retry_until_up("GetClock", f.server, fetch_clock)) return 0;
    spdlog::info("building '{}': {} rooms, {} doors, {} stations; clock speed {:.1f}x", building.name,
                 building.rooms.size(), building.doors.size(), building.stations.size(), clock.speed());
    if (!f.truth_out.empty()) {
        write_truth(f.truth_out, *schedule, building);
        spdlog::info("ground truth written to {}", f.truth_out);
    }

    std::vector<sim::SimDoor> doors;
    for (const auto& d : building.doors) {
        const auto* room = building.room(d.room_id);
        doors.push_back({d.id, d.position, d.room_id, room != nullptr ? room->kind : ""});
    }
    sim::DoorSimulator door_sim(*schedule, doors, static_cast<uint64_t>(f.seed));
    sim::DoorBroadcaster broadcaster;
    sim::DoorSensorsService door_service(broadcaster);

    std::map<int, sim::ChargingStation> stations;
    for (const auto& s : building.stations) {
        stations.emplace(s.id, sim::ChargingStation(s.id, {f.charge_rate}));
    }
    auto reporter = [&env](const sim::StationSnapshot& s) {
        grpc::ClientContext ctx;
        ctx.set_deadline(deadline(2));
        v1::UpdateChargingStationRequest req;
        req.set_id(s.id);
        req.set_status(sim::to_proto(s.state));
        req.set_robot_id(s.robot_id);
        req.set_battery_level(s.battery_pct);
        req.set_remaining_seconds(s.remaining_s);
        v1::ChargingStation out;
        if (auto st = env->UpdateChargingStation(&ctx, req, &out); !st.ok()) {
            spdlog::warn("station {}: update to the server failed: {}", s.id, st.error_message());
        }
    };
    sim::ChargingStationsService station_service(std::move(stations), clock, reporter,
                                                 std::chrono::milliseconds(100), std::chrono::milliseconds(1000));

    grpc::ServerBuilder builder;
    builder.AddListeningPort(f.listen, grpc::InsecureServerCredentials());
    // Robots ping every 20 s even without calls: allow it instead of answering with GOAWAY.
    builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
    builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10000);
    builder.RegisterService(&door_service);
    builder.RegisterService(&station_service);
    auto server = builder.BuildAndStart();
    if (!server) {
        spdlog::error("cannot listen on {}", f.listen);
        return 1;
    }
    spdlog::info("roomwise-sim serving DoorSensors and ChargingStations on {}", f.listen);
    station_service.report_all();

    sim::WorkloadConfig wc;
    wc.tasks_per_hour = f.workload_rate;
    wc.chain_fraction = f.chain_fraction;
    wc.room_fraction = f.room_fraction;
    wc.deadline_fraction = f.deadline_fraction;
    wc.deadline_min = f.deadline_min;
    wc.seed = static_cast<uint64_t>(f.seed) * 7919 + 1;
    if (f.workload_from_epoch) wc.start = clock.epoch();
    sim::WorkloadGenerator workload(wc, *building_map);

    sim::SubmissionQueue submissions([&](const sim::Submission& s) { submit(*tasks, s); });
    std::size_t max_backlog = 0;  // submissions waiting for the server: is it keeping up?
    auto next_broadcast = domain::steady_now();
    auto next_clock = domain::steady_now() + std::chrono::seconds(5);
    while (!common::Shutdown::requested()) {
        const auto now = clock.now();
        door_sim.advance(now);
        const auto steady = domain::steady_now();
        if (steady >= next_broadcast) {
            next_broadcast = steady + std::chrono::milliseconds(f.broadcast_ms);
            v1::DoorBroadcast b;
            for (const auto& s : door_sim.states()) {
                auto* d = b.add_doors();
                d->set_door_id(s.door_id);
                *d->mutable_position() = common::to_proto(s.position);
                *d->mutable_timestamp() = common::to_proto(now);
                d->set_open(s.open);
            }
            broadcaster.publish(std::move(b));
        }
        if (steady >= next_clock) {
            next_clock = steady + std::chrono::seconds(5);
            (void)fetch_clock();  // follows a re-anchored or re-speeded server clock
        }
        submissions.push(workload.due(now));
        max_backlog = std::max(max_backlog, submissions.backlog());
        common::Shutdown::wait_for(std::chrono::milliseconds(f.tick));
    }
    spdlog::info("roomwise-sim stopping: {} workload submissions not sent, at most {} were waiting",
                 submissions.backlog(), max_backlog);
    submissions.stop();
    broadcaster.stop();
    server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
    return 0;
}
