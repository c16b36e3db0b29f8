// roomwise-vda5050: the VDA 5050 2.1.0 bridge (docs/vda5050.md). Composition root only: flags,
// the broker client, one VehicleLink per configured vehicle, /metrics.

#include <grpcpp/grpcpp.h>
#include <httplib.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/backoff.hpp"
#include "common/fetch_building.hpp"
#include "common/flags.hpp"
#include "common/proto_convert.hpp"
#include "common/server_connection.hpp"
#include "common/shutdown.hpp"
#include "roomwise/v1/environment.grpc.pb.h"
#include "spdlog/spdlog.h"
#include "vda5050_bridge/broker_flags.hpp"
#include "vda5050_bridge/door_sensor_map.hpp"
#include "vda5050_bridge/message_counter.hpp"
#include "vda5050_bridge/message_decoder.hpp"
#include "vda5050_bridge/message_publisher.hpp"
#include "vda5050_bridge/messages.hpp"
#include "vda5050_bridge/mqtt_client.hpp"
#include "vda5050_bridge/sensor_link.hpp"
#include "vda5050_bridge/vehicle_link.hpp"
#include "vda5050_bridge/version.hpp"

namespace {

namespace v1 = roomwise::v1;
using namespace roomwise;
using namespace roomwise::vda5050;

struct BridgeFlags {
    std::string server = "127.0.0.1:50051";
    std::string interface_name = "uagv";
    std::string manufacturer;
    std::string serial_numbers;
    std::string robot_id_prefix;
    int release_nodes = 0;
    bool sense_doors = true;
    std::string metrics_listen;
    std::string door_sensor_map;
    std::string door_sensor_name = "door-sensors";
    int door_sensor_remeasure_s = 60;
    int keep_alive_s = 15;
    std::string log_level = "info";
};

// The value of --config in argv (either form), or empty.
std::string config_path(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--config" && i + 1 < argc) return argv[i + 1];
        if (a.rfind("--config=", 0) == 0) return a.substr(9);
    }
    return {};
}

// The config file layer: each key of the YAML map is a flag name; its value becomes the flag's
// ROOMWISE_* variable unless that is set already, so flags win over the environment and the
// environment over the file. A list (serial-numbers: [a, b]) becomes "a,b". Unknown keys are
// an error naming the key.
absl::Status apply_config_file(const std::string& path, const common::FlagParser& parser) {
    YAML::Node root;
    try {
        root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
        return absl::InvalidArgumentError(absl::StrCat("--config ", path, ": ", e.what()));
    }
    if (!root.IsMap())
        return absl::InvalidArgumentError(absl::StrCat("--config ", path, " is not a YAML map"));
    for (const auto& kv : root) {
        const auto key = kv.first.as<std::string>();
        if (key == "config" || !parser.has(key)) {
            return absl::InvalidArgumentError(
                absl::StrCat("--config ", path, ": unknown setting '", key, "'"));
        }
        std::string value;
        if (kv.second.IsSequence()) {
            for (const auto& v : kv.second)
                absl::StrAppend(&value, value.empty() ? "" : ",", v.as<std::string>());
        } else if (kv.second.IsScalar()) {
            value = kv.second.as<std::string>();
        } else {
            return absl::InvalidArgumentError(
                absl::StrCat("--config ", path, ": '", key, "' must be a value or a list"));
        }
        ::setenv(common::FlagParser::env_name(key).c_str(), value.c_str(), /*overwrite=*/0);
    }
    return absl::OkStatus();
}

}  // namespace

int main(int argc, char** argv) {
    BridgeFlags f;
    BrokerConfig broker;
    broker.client_id = "roomwise-vda5050";
    common::FlagParser parser("roomwise-vda5050");
    parser.add("server", &f.server, "Roomwise server gRPC address");
    add_broker_flags(parser, &broker, &f.keep_alive_s);
    parser.add("broker-client-id", &broker.client_id, "MQTT client id of the bridge");
    parser.add("interface-name", &f.interface_name, "VDA 5050 interfaceName (first topic level)");
    parser.add("manufacturer", &f.manufacturer,
               "the vehicles' manufacturer (topic level and header field)");
    parser.add("serial-numbers", &f.serial_numbers,
               "comma-separated serial numbers of the vehicles to bridge");
    parser.add("robot-id-prefix", &f.robot_id_prefix,
               "robot id at the server: this prefix + serial number");
    parser.add("release-nodes", &f.release_nodes,
               "nodes released per order (update); 0: the whole route at once");
    parser.add("sense-doors", &f.sense_doors, "put roomwise.senseDoor actions on door nodes");
    parser.add("metrics-listen", &f.metrics_listen, "host:port to serve /metrics on (empty: none)");
    parser.add(
        "door-sensor-map", &f.door_sensor_map,
        "YAML file mapping door contact sensor topics to doors (docs/vda5050.md; empty: none)");
    parser.add("door-sensor-name", &f.door_sensor_name,
               "the sensor name the door sensors report under (ReportDoorStates; with auth on, "
               "the name of a token with role sensor)");
    parser.add("door-sensor-remeasure-s", &f.door_sensor_remeasure_s,
               "an unchanged sensor state becomes a measurement again after this many seconds");
    parser.add("log-level", &f.log_level, "trace, debug, info, warn, error");
    common::ServerConnection connection;
    common::add_connection_flags(parser, &connection);
    std::string config_file;
    parser.add("config", &config_file,
               "YAML file of settings (keys: these flag names; flags and env win)");
    if (const auto path = config_path(argc, argv); !path.empty()) {
        if (auto st = apply_config_file(path, parser); !st.ok()) {
            std::cerr << "roomwise-vda5050: " << st.message() << "\n";
            return 2;
        }
    }
    if (auto s = parser.parse(argc, argv); !s.ok()) {
        std::cerr << "roomwise-vda5050: " << s.message() << "\n";
        return 2;
    }
    if (parser.help_requested()) {
        std::cout << parser.usage();
        return 0;
    }
    broker.keep_alive = std::chrono::seconds(f.keep_alive_s);
    std::vector<std::string> serials;
    for (auto s : absl::StrSplit(f.serial_numbers, ',', absl::SkipWhitespace()))
        serials.emplace_back(s);
    for (const auto& [field, value] : std::vector<std::pair<std::string, std::string>>{
             {"--interface-name", f.interface_name}, {"--manufacturer", f.manufacturer}}) {
        if (auto st = check_topic_level(field, value); !st.ok()) {
            std::cerr << "roomwise-vda5050: " << st.message() << "\n";
            return 2;
        }
    }
    for (const auto& s : serials) {
        if (auto st = check_topic_level("a serial number of --serial-numbers", s); !st.ok()) {
            std::cerr << "roomwise-vda5050: " << st.message() << "\n";
            return 2;
        }
    }
    if (serials.empty() || f.release_nodes < 0 || f.keep_alive_s < 1 || broker.port < 1 ||
        broker.port > 65535) {
        std::cerr << "roomwise-vda5050: need --serial-numbers (got '" << f.serial_numbers
                  << "'), --release-nodes >= 0 (" << f.release_nodes
                  << "), --broker-keep-alive-s >= 1 (" << f.keep_alive_s
                  << "), --broker-port 1..65535 (" << broker.port << ")\n";
        return 2;
    }
    spdlog::set_level(spdlog::level::from_str(f.log_level));
    common::Shutdown::install_signal_handlers();

    auto validator = SchemaValidator::create();
    if (!validator.ok()) {
        spdlog::error("{}", std::string(validator.status().message()));
        return 1;
    }
    auto channel = common::make_server_channel(f.server, connection, grpc::ChannelArguments{});
    if (!channel.ok()) {
        std::cerr << "roomwise-vda5050: " << channel.status().message() << "\n";
        return 2;
    }
    const auto building_map = common::fetch_building(f.server, *channel, 11);
    if (!building_map) return common::Shutdown::requested() ? 0 : 1;

    std::optional<DoorSensorReader> sensors;
    std::unique_ptr<SensorLink> sensor_link;
    if (!f.door_sensor_map.empty()) {
        std::ifstream in(f.door_sensor_map);
        if (!in) {
            spdlog::error("cannot read --door-sensor-map {}", f.door_sensor_map);
            return 2;
        }
        std::stringstream text;
        text << in.rdbuf();
        std::set<int> doors;
        for (const auto& d : building_map->building.doors) doors.insert(d.id);
        auto mappings = parse_door_sensor_map(text.str(), doors);
        if (!mappings.ok()) {
            spdlog::error("--door-sensor-map {}: {}", f.door_sensor_map,
                          std::string(mappings.status().message()));
            return 2;
        }
        spdlog::info("{} door contact sensor(s) from {}", mappings->size(), f.door_sensor_map);
        sensors.emplace(std::move(*mappings),
                        std::chrono::seconds(std::max(1, f.door_sensor_remeasure_s)));
        sensor_link = std::make_unique<SensorLink>(f.door_sensor_name, *channel);
    }

    MessageCounter counter;
    MessageDecoder decoder(*validator);
    MqttClient mqtt(broker, std::nullopt);
    MessagePublisher publisher(mqtt, *validator, counter);

    std::map<std::string, std::unique_ptr<VehicleLink>> links;  // by serial number
    std::vector<std::string> filters;
    for (const auto& serial : serials) {
        VehicleLinkConfig vc;
        vc.vehicle = VehicleId{f.interface_name, f.manufacturer, serial};
        vc.robot_id = f.robot_id_prefix + serial;
        for (const auto& d : building_map->building.doors) vc.orders.door_points[d.id] = d.position;
        vc.orders.release_nodes = static_cast<std::size_t>(f.release_nodes);
        vc.orders.sense_doors = f.sense_doors;
        for (auto t : {Topic::kState, Topic::kConnection, Topic::kFactsheet})
            filters.push_back(topic_name(vc.vehicle, t));
        links.emplace(serial, std::make_unique<VehicleLink>(vc, *channel, publisher));
    }
    if (sensors) {
        for (const auto& t : sensors->topics()) filters.push_back(t);
    }
    mqtt.on_message([&](const std::string& topic, const std::string& payload) {
        if (sensors) {
            auto reading = sensors->on_message(topic, payload, domain::wall_now());
            if (auto* rej = std::get_if<Rejection>(&reading)) {
                counter.sensor_rejected(rej->reason);
                spdlog::warn("rejected a door sensor message: {}", rej->message);
                return;
            }
            if (const auto& o = std::get<std::optional<agent::DoorObservation>>(reading)) {
                counter.sensor_reading(true);
                sensor_link->add(*o);
                return;
            }
            const auto t = sensors->topics();
            if (std::find(t.begin(), t.end(), topic) != t.end()) {
                counter.sensor_reading(false);
                return;
            }
        }
        const auto parsed = parse_topic(topic);
        if (!parsed) return;
        auto it = links.find(parsed->vehicle.serial_number);
        if (it == links.end() || parsed->vehicle.manufacturer != f.manufacturer) return;
        auto result = decoder.decode(parsed->topic, payload);
        if (auto* rej = std::get_if<Rejection>(&result)) {
            counter.rejected(parsed->topic, rej->reason);
            spdlog::warn("rejected a message on {}: {}", topic, rej->message);
            return;
        }
        auto& doc = std::get<nlohmann::json>(result);
        // The header must name the vehicle of the topic (a misconfigured or spoofing sender).
        if (parsed->topic != Topic::kVisualization &&
            (doc.value("manufacturer", "") != f.manufacturer ||
             doc.value("serialNumber", "") != parsed->vehicle.serial_number)) {
            counter.rejected(parsed->topic, RejectReason::kWrongVehicle);
            spdlog::warn("rejected a message on {}: header names {}/{}", topic,
                         printable(doc.value("manufacturer", "")),
                         printable(doc.value("serialNumber", "")));
            return;
        }
        if (parsed->topic == Topic::kFactsheet) {
            if (auto fs = parse_factsheet(doc); !fs.ok()) {
                counter.rejected(parsed->topic, RejectReason::kUnusable);
                spdlog::warn("rejected a message on {}: {}", topic, std::string(fs.status().message()));
                return;
            }
        }
        counter.accepted(parsed->topic);
        it->second->deliver(parsed->topic, std::move(doc));
    });
    mqtt.subscribe(filters, 1);
    while (!common::Shutdown::requested()) {
        const auto st = mqtt.connect(std::chrono::milliseconds(5000));
        if (st.ok()) break;
        spdlog::warn("{}", std::string(st.message()));
        common::Shutdown::wait_for(std::chrono::milliseconds(1000));
    }

    httplib::Server metrics;
    std::thread metrics_thread;
    if (!f.metrics_listen.empty()) {
        const auto colon = f.metrics_listen.rfind(':');
        const std::string host = f.metrics_listen.substr(0, colon);
        const int port =
            colon == std::string::npos ? 0 : std::atoi(f.metrics_listen.c_str() + colon + 1);
        metrics.Get("/metrics", [&](const httplib::Request&, httplib::Response& res) {
            res.set_content(counter.exposition(), "text/plain; version=0.0.4");
        });
        if (!metrics.bind_to_port(host, port)) {
            spdlog::error("cannot listen on {} for /metrics", f.metrics_listen);
            return 1;
        }
        metrics_thread = std::thread([&] { metrics.listen_after_bind(); });
    }
    spdlog::info("roomwise-vda5050 (VDA 5050 {}) bridging {} vehicle(s) of {} on {}:{}",
                 kProtocolVersion, links.size(), f.manufacturer, broker.host, broker.port);

    std::vector<std::thread> threads;
    for (auto& [serial, link] : links) threads.emplace_back([&l = *link] { l.run(); });
    if (sensor_link) threads.emplace_back([&] { sensor_link->run(); });
    for (auto& t : threads) t.join();
    if (metrics_thread.joinable()) {
        metrics.stop();
        metrics_thread.join();
    }
    mqtt.disconnect();
    spdlog::info("roomwise-vda5050 stopped");
    return 0;
}
