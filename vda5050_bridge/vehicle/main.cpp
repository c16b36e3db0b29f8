// roomwise-vda5050-vehicle: one simulated VDA 5050 2.1.0 vehicle (docs/vda5050.md). It speaks
// only MQTT to the fleet side and reads the simulator's door broadcast as a robot's sensor
// would; motion, battery and sensing are the agent's.

#include <grpcpp/grpcpp.h>

#include <iostream>
#include <mutex>
#include <thread>

#include "common/backoff.hpp"
#include "domain/clock.hpp"
#include "common/flags.hpp"
#include "common/proto_convert.hpp"
#include "common/shutdown.hpp"
#include "roomwise/v1/simulation.grpc.pb.h"
#include "spdlog/spdlog.h"
#include "vda5050_bridge/broker_flags.hpp"
#include "vda5050_bridge/message_counter.hpp"
#include "vda5050_bridge/message_decoder.hpp"
#include "vda5050_bridge/message_publisher.hpp"
#include "vda5050_bridge/mqtt_client.hpp"
#include "vda5050_bridge/vehicle/simulated_vehicle.hpp"
#include "vda5050_bridge/version.hpp"

namespace {

namespace v1 = roomwise::v1;
using namespace roomwise;
using namespace roomwise::vda5050;

struct VehicleFlags {
    std::string sim = "127.0.0.1:50061";
    std::string interface_name = "uagv";
    std::string manufacturer = "roomwise";
    std::string serial_number = "sim-1";
    double start_x = 1.0;
    double start_y = 10.0;
    double start_yaw = 0.0;
    double battery = 100.0;
    double speed = 1.0;
    double turn_rate = 1.5;
    double sensor_range = 1.5;
    int state_every_ms = 1000;
    int tick = 50;
    int keep_alive_s = 3;
    bool factsheet_on_connect = true;
    std::string log_level = "info";
};

// Cancels the door broadcast's blocked Read from the main thread at shutdown.
struct CancelSlot {
    std::mutex mu;
    grpc::ClientContext* ctx = nullptr;
    void set(grpc::ClientContext* c) {
        std::lock_guard lock(mu);
        ctx = c;
    }
    void cancel() {
        std::lock_guard lock(mu);
        if (ctx != nullptr) ctx->TryCancel();
    }
};

}  // namespace

int main(int argc, char** argv) {
    VehicleFlags f;
    BrokerConfig broker;
    common::FlagParser parser("roomwise-vda5050-vehicle");
    add_broker_flags(parser, &broker, &f.keep_alive_s);
    parser.add("sim", &f.sim, "simulator gRPC address (door broadcast)");
    parser.add("interface-name", &f.interface_name, "VDA 5050 interfaceName");
    parser.add("manufacturer", &f.manufacturer, "manufacturer (topic level and header)");
    parser.add("serial-number", &f.serial_number, "serial number (topic level and header)");
    parser.add("start-x", &f.start_x, "start x, m");
    parser.add("start-y", &f.start_y, "start y, m");
    parser.add("start-yaw", &f.start_yaw, "start heading, rad");
    parser.add("battery", &f.battery, "start battery, percent");
    parser.add("drive-speed-mps", &f.speed, "driving speed, m/s (as roomwise-agent)");
    parser.add("turn-rate", &f.turn_rate, "turning speed, rad/s");
    parser.add("sensor-range", &f.sensor_range, "door sensor range, m");
    parser.add("state-every-ms", &f.state_every_ms,
               "state message at least this often (VDA 5050: on events, and at least every 30 s)");
    parser.add("tick", &f.tick, "control step, wall ms");
    parser.add("factsheet-on-connect", &f.factsheet_on_connect,
               "publish the (retained) factsheet after each broker connect; false: only when "
               "asked with the instant action factsheetRequest");
    parser.add("log-level", &f.log_level, "trace, debug, info, warn, error");
    if (auto s = parser.parse(argc, argv); !s.ok()) {
        std::cerr << "roomwise-vda5050-vehicle: " << s.message() << "\n";
        return 2;
    }
    if (parser.help_requested()) {
        std::cout << parser.usage();
        return 0;
    }
    for (const auto& [field, value] :
         std::vector<std::pair<std::string, std::string>>{{"--interface-name", f.interface_name},
                                                          {"--manufacturer", f.manufacturer},
                                                          {"--serial-number", f.serial_number}}) {
        if (auto st = check_topic_level(field, value); !st.ok()) {
            std::cerr << "roomwise-vda5050-vehicle: " << st.message() << "\n";
            return 2;
        }
    }
    if (f.speed <= 0 || f.turn_rate <= 0 || f.tick < 1 || f.battery < 0 || f.battery > 100 ||
        f.state_every_ms < 1 || f.state_every_ms > 30000 || f.keep_alive_s < 1) {
        std::cerr << "roomwise-vda5050-vehicle: need --drive-speed-mps > 0 (" << f.speed
                  << "), --turn-rate > 0 (" << f.turn_rate << "), --tick >= 1 (" << f.tick
                  << "), --battery 0..100 (" << f.battery << "), --state-every-ms 1..30000 ("
                  << f.state_every_ms << "), --broker-keep-alive-s >= 1 (" << f.keep_alive_s
                  << ")\n";
        return 2;
    }
    spdlog::set_level(spdlog::level::from_str(f.log_level));
    common::Shutdown::install_signal_handlers();
    broker.keep_alive = std::chrono::seconds(f.keep_alive_s);
    if (broker.client_id.empty()) broker.client_id = "vehicle-" + f.serial_number;

    auto validator = SchemaValidator::create();
    if (!validator.ok()) {
        spdlog::error("{}", std::string(validator.status().message()));
        return 1;
    }
    const VehicleId id{f.interface_name, f.manufacturer, f.serial_number};
    SimulatedVehicleConfig config;
    config.id = id;
    config.motion = {f.speed, f.turn_rate};
    config.sensing.range_m = f.sensor_range;
    std::mutex mu;  // guards vehicle
    SimulatedVehicle vehicle(config, domain::Pose2{f.start_x, f.start_y, f.start_yaw}, f.battery);

    MessageCounter counter;
    MessageDecoder decoder(*validator);
    // The last will needs a client; the publisher needs the client: build the will first with a
    // validator-only check, then the client.
    nlohmann::json will_json =
        to_json(Connection{Header{0, domain::wall_now(), id}, ConnectionState::kConnectionBroken});
    if (auto st = (*validator)->validate(Topic::kConnection, will_json); !st.ok()) {
        spdlog::error("{}", std::string(st.message()));
        return 1;
    }
    const auto rules = topic_rules(Topic::kConnection);
    MqttClient mqtt(broker, OutgoingMessage{topic_name(id, Topic::kConnection), will_json.dump(),
                                            rules.qos, rules.retained});
    MessagePublisher publisher(mqtt, *validator, counter);
    auto header = [&](Topic t) {
        return Header{publisher.next_header_id(id, t), domain::wall_now(), id};
    };

    mqtt.on_message([&](const std::string& topic, const std::string& payload) {
        const auto parsed = parse_topic(topic);
        if (!parsed || !(parsed->vehicle == id)) return;
        auto result = decoder.decode(parsed->topic, payload);
        if (auto* rej = std::get_if<Rejection>(&result)) {
            counter.rejected(parsed->topic, rej->reason);
            spdlog::warn("{}: rejected a message on {}: {}", f.serial_number, topic, rej->message);
            return;
        }
        const auto& doc = std::get<nlohmann::json>(result);
        counter.accepted(parsed->topic);
        const auto now = domain::wall_now();
        std::lock_guard lock(mu);
        if (parsed->topic == Topic::kOrder) {
            if (auto o = parse_order(doc); o.ok()) {
                spdlog::info("{}: order {} update {} with {} nodes", f.serial_number, o->order_id,
                             o->order_update_id, o->nodes.size());
                vehicle.on_order(*o, now);
            }
        } else if (parsed->topic == Topic::kInstantActions) {
            if (auto a = parse_instant_actions(doc); a.ok()) {
                for (const auto& action : a->actions)
                    spdlog::info("{}: instant action {}", f.serial_number, action.action_type);
                vehicle.on_instant_actions(*a, now);
            }
        }
    });
    mqtt.on_connected([&] {
        // After every (re)connect: ONLINE (retained) and the factsheet (retained).
        (void)publisher.publish(
            id, Topic::kConnection,
            to_json(Connection{header(Topic::kConnection), ConnectionState::kOnline}));
        if (!f.factsheet_on_connect) return;
        nlohmann::json fs;
        {
            std::lock_guard lock(mu);
            fs = vehicle.factsheet(header(Topic::kFactsheet));
        }
        (void)publisher.publish(id, Topic::kFactsheet, fs);
    });
    mqtt.subscribe({topic_name(id, Topic::kOrder), topic_name(id, Topic::kInstantActions)}, 0);
    while (!common::Shutdown::requested()) {
        const auto st = mqtt.connect(std::chrono::milliseconds(5000));
        if (st.ok()) break;
        spdlog::warn("{}", std::string(st.message()));
        common::Shutdown::wait_for(std::chrono::milliseconds(1000));
    }

    // The door broadcast, as the agent's sensor reads it.
    CancelSlot doors_cancel;
    std::thread doors([&] {
        auto channel = grpc::CreateChannel(f.sim, grpc::InsecureChannelCredentials());
        auto stub = v1::DoorSensors::NewStub(channel);
        common::Backoff backoff(std::chrono::milliseconds(200), std::chrono::milliseconds(5000), 3);
        while (!common::Shutdown::requested()) {
            grpc::ClientContext ctx;
            doors_cancel.set(&ctx);
            v1::SubscribeDoorsRequest req;
            req.set_robot_id(f.serial_number);
            auto reader = stub->Subscribe(&ctx, req);
            v1::DoorBroadcast b;
            while (reader->Read(&b)) {
                std::vector<agent::DoorReading> readings;
                for (const auto& d : b.doors()) {
                    readings.push_back({d.door_id(), common::from_proto(d.position()), d.open(),
                                        common::from_proto(d.timestamp())});
                }
                std::lock_guard lock(mu);
                vehicle.set_doors(std::move(readings));
            }
            (void)reader->Finish();
            doors_cancel.set(nullptr);
            {
                std::lock_guard lock(mu);
                vehicle.clear_doors();
            }
            common::Shutdown::wait_for(backoff.next());
        }
    });

    spdlog::info("{}: VDA 5050 {} vehicle at ({:.2f}, {:.2f}) on {}:{}", f.serial_number,
                 kProtocolVersion, f.start_x, f.start_y, broker.host, broker.port);
    const auto tick = std::chrono::milliseconds(f.tick);
    const auto state_every = std::chrono::milliseconds(f.state_every_ms);
    auto last_wall = domain::wall_now();
    auto last_state = domain::steady_now() - state_every;
    auto next_tick = domain::steady_now();
    while (!common::Shutdown::requested()) {
        const auto now = domain::wall_now();
        std::optional<State> state;
        std::optional<nlohmann::json> visualization;
        std::optional<nlohmann::json> factsheet;
        {
            std::lock_guard lock(mu);
            vehicle.step(domain::Seconds(now - last_wall), now);
            last_wall = now;
            const bool event = vehicle.take_event();
            const auto steady = domain::steady_now();
            if (event || steady - last_state >= state_every) {
                state = vehicle.state(header(Topic::kState));
                if (steady - last_state >= state_every) {
                    visualization =
                        visualization_json(header(Topic::kVisualization), state->position);
                }
                last_state = steady;
            }
            if (vehicle.take_factsheet_request())
                factsheet = vehicle.factsheet(header(Topic::kFactsheet));
        }
        if (state) (void)publisher.publish(id, Topic::kState, to_json(*state));
        if (visualization) (void)publisher.publish(id, Topic::kVisualization, *visualization);
        if (factsheet) (void)publisher.publish(id, Topic::kFactsheet, *factsheet);
        next_tick += tick;
        const auto steady = domain::steady_now();
        if (next_tick < steady) next_tick = steady;
        common::Shutdown::wait_for(
            std::chrono::duration_cast<std::chrono::milliseconds>(next_tick - steady));
    }
    doors_cancel.cancel();
    doors.join();
    // Going offline in a coordinated way: OFFLINE, then a clean disconnect (no last will).
    auto offline = publisher.prepare(
        id, Topic::kConnection,
        to_json(Connection{header(Topic::kConnection), ConnectionState::kOffline}));
    mqtt.disconnect(offline.ok() ? std::optional<OutgoingMessage>(*offline) : std::nullopt);
    spdlog::info("{}: stopped", f.serial_number);
    return 0;
}
