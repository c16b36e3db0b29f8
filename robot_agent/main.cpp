// roomwise-agent: one (or --count N) simulated office robot(s), see docs/agent.md.

#include <grpcpp/grpcpp.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <thread>

#include "common/backoff.hpp"
#include "common/fetch_building.hpp"
#include "common/flags.hpp"
#include "common/proto_convert.hpp"
#include "common/shutdown.hpp"
#include "domain/corridor_points.hpp"
#include "robot_agent/robot_session.hpp"
#include "roomwise/v1/environment.grpc.pb.h"
#include "spdlog/spdlog.h"

namespace {

namespace v1 = roomwise::v1;
using namespace roomwise;

struct AgentFlags {
    std::string server = "127.0.0.1:50051";
    std::string sim = "127.0.0.1:50061";
    std::string robot_id;
    double start_x = std::numeric_limits<double>::quiet_NaN();
    double start_y = std::numeric_limits<double>::quiet_NaN();
    double start_yaw = 0.0;
    double battery = 100.0;
    double speed = 0.5;
    double turn_rate = 1.0;
    double w_position = 0.05;
    double w_angle = 0.02;
    double sensor_range = 1.5;
    int count = 1;
    int tick = 50;
    std::string log_level = "info";
};

std::string default_robot_id() {
    if (const char* h = std::getenv("HOSTNAME"); h != nullptr && *h != '\0') {
        return std::string("robot-") + h;
    }
    return "robot-1";
}

// Index of a robot in the default start slots: its trailing number ("robot-3" -> 2).
std::size_t start_slot(const std::string& id) {
    std::size_t end = id.size();
    std::size_t begin = end;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(id[begin - 1])) != 0) --begin;
    if (begin < end && end - begin < 6) {
        const auto n = std::stoul(id.substr(begin));
        return n > 0 ? n - 1 : 0;
    }
    return std::hash<std::string>{}(id) % 16;
}

}  // namespace

int main(int argc, char** argv) {
    AgentFlags f;
    f.robot_id = default_robot_id();
    common::FlagParser parser("roomwise-agent");
    parser.add("server", &f.server, "server gRPC address");
    parser.add("sim", &f.sim, "simulator gRPC address (door sensors, charging stations)");
    parser.add("robot-id", &f.robot_id, "robot id (with --count N: suffixed -1..-N)");
    parser.add("start-x", &f.start_x, "start x, m (default: a free corridor point)");
    parser.add("start-y", &f.start_y, "start y, m (default: a free corridor point)");
    parser.add("start-yaw", &f.start_yaw, "start heading, rad");
    parser.add("battery", &f.battery, "start battery, percent");
    // Not "speed": that is the server's clock speed (ROOMWISE_SPEED), and an agent started in a
    // shell that exported it drove at 60 m/s (issue 14). The agent takes its clock from the server.
    parser.add("drive-speed-mps", &f.speed, "driving speed, m/s");
    parser.add("turn-rate", &f.turn_rate, "turning speed, rad/s");
    parser.add("w-position", &f.w_position, "true battery drain per metre, percent (eq. 3.1)");
    parser.add("w-angle", &f.w_angle, "true battery drain per radian, percent (eq. 3.1)");
    parser.add("sensor-range", &f.sensor_range, "door sensor range, m");
    parser.add("count", &f.count, "robots in this process");
    parser.add("tick", &f.tick, "control step, wall ms");
    parser.add("log-level", &f.log_level, "trace, debug, info, warn, error");
    common::ServerConnection connection;  // TLS files, client certificate, robot token
    common::add_connection_flags(parser, &connection);
    if (auto s = parser.parse(argc, argv); !s.ok()) {
        std::cerr << "roomwise-agent: " << s.message() << "\n";
        return 2;
    }
    if (parser.help_requested()) {
        std::cout << parser.usage();
        return 0;
    }
    if (f.count < 1 || f.speed <= 0 || f.turn_rate <= 0 || f.tick < 1 || f.battery < 0 ||
        f.battery > 100 || f.sensor_range < 0 || f.w_position < 0 || f.w_angle < 0) {
        std::cerr << "roomwise-agent: need --count >= 1 (got " << f.count << "), --drive-speed-mps > 0 (" << f.speed
                  << "), --turn-rate > 0 (" << f.turn_rate << "), --tick >= 1 (" << f.tick
                  << "), --battery in 0..100 (" << f.battery << "), non-negative --sensor-range and weights\n";
        return 2;
    }
    spdlog::set_level(spdlog::level::from_str(f.log_level));
    common::Shutdown::install_signal_handlers();

    auto building_channel = agent::make_robot_channel(f.server, false, connection);
    if (!building_channel.ok()) {
        std::cerr << "roomwise-agent: " << building_channel.status().message() << "\n";
        return 2;
    }
    const auto building_map = common::fetch_building(f.server, *building_channel, 7);
    if (!building_map) return common::Shutdown::requested() ? 0 : 1;

    std::vector<std::string> ids;
    if (f.count == 1) {
        ids.push_back(f.robot_id);
    } else {
        for (int i = 1; i <= f.count; ++i) ids.push_back(f.robot_id + "-" + std::to_string(i));
    }
    const bool start_given = std::isfinite(f.start_x) && std::isfinite(f.start_y);
    const auto slots = domain::corridor_points(*building_map, 64, 0.5, 1.5);

    std::vector<std::unique_ptr<agent::RobotSession>> sessions;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        agent::RobotConfig rc;
        rc.robot_id = ids[i];
        rc.motion = {f.speed, f.turn_rate};
        rc.battery = {f.w_position, f.w_angle};
        rc.sensing.range_m = f.sensor_range;
        for (const auto& d : building_map->building.doors) rc.door_points[d.id] = d.position;
        domain::Pose2 start{f.start_x, f.start_y, f.start_yaw};
        if (start_given) {
            // Several robots from one given point: a row 1 m apart along x.
            start.x_m += static_cast<double>(ids.size() > 1 ? i : 0);
        } else if (!slots.empty()) {
            const auto slot = ids.size() > 1 ? i : start_slot(ids[i]);
            const auto p = slots[slot % slots.size()];
            start = {p.x_m, p.y_m, f.start_yaw};
        } else {
            spdlog::error("no free corridor point in the building: give --start-x and --start-y");
            return 1;
        }
        spdlog::info("{}: start at ({:.2f}, {:.2f}, {:.2f}), battery {:.1f}%", ids[i], start.x_m, start.y_m,
                     start.yaw_rad, f.battery);
        agent::SessionConfig sc;
        sc.tick = std::chrono::milliseconds(f.tick);
        const bool own = ids.size() > 1;
        auto server_channel = agent::make_robot_channel(f.server, own, connection);
        auto sim_channel = agent::make_robot_channel(f.sim, own);
        if (!server_channel.ok() || !sim_channel.ok()) {
            std::cerr << "roomwise-agent: "
                      << (server_channel.ok() ? sim_channel.status() : server_channel.status()).message()
                      << "\n";
            return 2;
        }
        sessions.push_back(std::make_unique<agent::RobotSession>(sc, rc, start, f.battery,
                                                                 *server_channel, *sim_channel));
    }
    std::vector<std::thread> threads;
    for (auto& s : sessions) threads.emplace_back([&s] { s->run(); });
    for (auto& t : threads) t.join();
    spdlog::info("roomwise-agent stopped");
    return 0;
}
