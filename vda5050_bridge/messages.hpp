#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "domain/time.hpp"
#include "nlohmann/json.hpp"
#include "vda5050_bridge/vehicle_id.hpp"

namespace roomwise::vda5050 {

// The subset of the VDA 5050 2.1.0 messages Roomwise reads and writes, as plain values. The
// to_json functions write schema-valid messages (tests check that with SchemaValidator); the
// parse functions expect a document that already passed validation and fail (never throw) on
// anything they cannot use.

/// The header every message starts with (section 6.5.1). headerId counts per topic and sender.
struct Header {
    uint32_t header_id = 0;
    domain::Timestamp timestamp;
    VehicleId vehicle;  ///< manufacturer and serialNumber; interfaceName is not in the message
};

struct ActionParameter {
    std::string key;
    nlohmann::json value;  ///< string, number, boolean or array per the schema
};

/// Blocking types of section 6.6.
enum class BlockingType { kNone, kSoft, kHard };

struct Action {
    std::string action_type;
    std::string action_id;
    BlockingType blocking_type = BlockingType::kHard;
    std::vector<ActionParameter> parameters;
    std::string description;

    /// The parameter `key`, if present.
    [[nodiscard]] const nlohmann::json* parameter(const std::string& key) const;
};

struct Node {
    std::string node_id;
    uint32_t sequence_id = 0;
    bool released = true;
    std::optional<double> x_m, y_m, theta_rad;
    std::string map_id;
    std::vector<Action> actions;
};

struct Edge {
    std::string edge_id;
    uint32_t sequence_id = 0;
    bool released = true;
    std::string start_node_id;
    std::string end_node_id;
    std::optional<double> max_speed_mps;
    std::vector<Action> actions;
};

struct Order {
    Header header;
    std::string order_id;
    uint32_t order_update_id = 0;
    std::vector<Node> nodes;
    std::vector<Edge> edges;
};

struct InstantActions {
    Header header;
    std::vector<Action> actions;
};

enum class ActionStatus { kWaiting, kInitializing, kRunning, kFinished, kFailed };
enum class ErrorLevel { kWarning, kFatal };
enum class ConnectionState { kOnline, kOffline, kConnectionBroken };

struct ActionState {
    std::string action_id;
    std::string action_type;
    ActionStatus status = ActionStatus::kWaiting;
    std::string result_description;
};

struct Reference {
    std::string key;
    std::string value;
};

struct VehicleError {
    std::string error_type;
    ErrorLevel level = ErrorLevel::kWarning;
    std::string description;
    std::vector<Reference> references;
};

struct Information {
    std::string info_type;
    std::string description;
    std::vector<Reference> references;
    bool debug = false;  ///< infoLevel DEBUG (else INFO)
};

struct NodeState {
    std::string node_id;
    uint32_t sequence_id = 0;
    bool released = true;
};

struct EdgeState {
    std::string edge_id;
    uint32_t sequence_id = 0;
    bool released = true;
};

struct AgvPosition {
    double x_m = 0;
    double y_m = 0;
    double theta_rad = 0;
    std::string map_id;
    bool initialized = true;
};

/// The state message (section 6.10), as far as Roomwise uses it.
struct State {
    Header header;
    std::string order_id;
    uint32_t order_update_id = 0;
    std::string last_node_id;
    uint32_t last_node_sequence_id = 0;
    std::vector<NodeState> node_states;
    std::vector<EdgeState> edge_states;
    std::optional<AgvPosition> position;
    bool driving = false;
    bool paused = false;
    std::vector<ActionState> action_states;
    double battery_charge_pct = 0;  ///< batteryState.batteryCharge, percent 0..100
    bool charging = false;
    std::string operating_mode = "AUTOMATIC";
    std::vector<VehicleError> errors;
    std::vector<Information> information;
    bool e_stop_none = true;  ///< safetyState.eStop == NONE
};

struct Connection {
    Header header;
    ConnectionState state = ConnectionState::kOnline;
};

/// The factsheet fields Roomwise keeps and shows on the robot (section 6.15). The schema
/// requires all but series_description, yet the mapping does not rely on it: a field that is
/// missing reads as empty (max speed and load as nullopt).
struct Factsheet {
    std::string version;  ///< the protocol version of the message, "2.1.0"
    std::string manufacturer;
    std::string serial_number;
    std::string series_name;         ///< typeSpecification.seriesName
    std::string series_description;  ///< typeSpecification.seriesDescription (optional)
    std::string agv_kinematic;       ///< DIFF, OMNI, THREEWHEEL
    std::string agv_class;           ///< FORKLIFT, CONVEYOR, TUGGER, CARRIER
    std::optional<double> max_speed_mps;  ///< physicalParameters.speedMax
    std::optional<double> max_load_kg;    ///< typeSpecification.maxLoadMass
    std::vector<std::string> localization_types;
    std::vector<std::string> navigation_types;
    std::vector<std::string> actions;  ///< protocolFeatures.agvActions' actionTypes, in order

    /// One line for logs: "series X (DIFF, CARRIER), max 1.50 m/s, max load 10.0 kg, actions [...]".
    [[nodiscard]] std::string text() const;
    bool operator==(const Factsheet&) const = default;
};

/// What the server accepts of a factsheet (roomwise.v1.RobotFactsheet): each string at most
/// this many bytes, each list at most kFactsheetMaxEntries entries.
inline constexpr std::size_t kFactsheetMaxTextBytes = 256;
inline constexpr std::size_t kFactsheetMaxEntries = 256;

[[nodiscard]] const char* to_string(ActionStatus s);
[[nodiscard]] const char* to_string(ConnectionState s);

[[nodiscard]] nlohmann::json to_json(const Order& order);
[[nodiscard]] nlohmann::json to_json(const InstantActions& actions);
[[nodiscard]] nlohmann::json to_json(const State& state);
[[nodiscard]] nlohmann::json to_json(const Connection& connection);
/// A visualization message: header and position only.
[[nodiscard]] nlohmann::json visualization_json(const Header& header,
                                                const std::optional<AgvPosition>& position);

[[nodiscard]] absl::StatusOr<Order> parse_order(const nlohmann::json& j);
[[nodiscard]] absl::StatusOr<InstantActions> parse_instant_actions(const nlohmann::json& j);
[[nodiscard]] absl::StatusOr<State> parse_state(const nlohmann::json& j);
[[nodiscard]] absl::StatusOr<Connection> parse_connection(const nlohmann::json& j);
/// The factsheet of a schema-valid message; INVALID_ARGUMENT naming the field when it is no
/// object, or a string or list is beyond what the server accepts (kFactsheetMaxTextBytes,
/// kFactsheetMaxEntries), or a number is not finite (the schema allows 1e400 as a number).
[[nodiscard]] absl::StatusOr<Factsheet> parse_factsheet(const nlohmann::json& j);

}  // namespace roomwise::vda5050
