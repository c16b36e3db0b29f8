#include "vda5050_bridge/messages.hpp"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "vda5050_bridge/version.hpp"
#include "vda5050_bridge/wire_time.hpp"

namespace roomwise::vda5050 {
namespace {

using nlohmann::json;

json header_json(const Header& h) {
    return {{"headerId", h.header_id},
            {"timestamp", format_wire_time(h.timestamp)},
            {"version", kProtocolVersion},
            {"manufacturer", h.vehicle.manufacturer},
            {"serialNumber", h.vehicle.serial_number}};
}

const char* to_string(BlockingType b) {
    switch (b) {
        case BlockingType::kNone:
            return "NONE";
        case BlockingType::kSoft:
            return "SOFT";
        case BlockingType::kHard:
            return "HARD";
    }
    return "HARD";
}

json action_json(const Action& a) {
    json params = json::array();
    for (const auto& p : a.parameters) params.push_back({{"key", p.key}, {"value", p.value}});
    json out = {{"actionType", a.action_type},
                {"actionId", a.action_id},
                {"blockingType", to_string(a.blocking_type)},
                {"actionParameters", params}};
    if (!a.description.empty()) out["actionDescription"] = a.description;
    return out;
}

json actions_json(const std::vector<Action>& actions) {
    json out = json::array();
    for (const auto& a : actions) out.push_back(action_json(a));
    return out;
}

json references_json(const std::vector<Reference>& refs) {
    json out = json::array();
    for (const auto& r : refs)
        out.push_back({{"referenceKey", r.key}, {"referenceValue", r.value}});
    return out;
}

// Field readers for documents that passed the schema: a missing optional field gives the
// default; a wrong type cannot occur after validation but is still a value error, not a throw.
std::string str(const json& j, const char* key, std::string def = "") {
    auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : def;
}

double num(const json& j, const char* key, double def = 0) {
    auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : def;
}

uint32_t uint(const json& j, const char* key) {
    auto it = j.find(key);
    if (it == j.end() || !it->is_number()) return 0;
    const double v = it->get<double>();
    return v < 0 || v > 4294967295.0 ? 0 : static_cast<uint32_t>(v);
}

bool boolean(const json& j, const char* key, bool def = false) {
    auto it = j.find(key);
    return it != j.end() && it->is_boolean() ? it->get<bool>() : def;
}

const json& arr(const json& j, const char* key) {
    static const json kEmpty = json::array();
    auto it = j.find(key);
    return it != j.end() && it->is_array() ? *it : kEmpty;
}

absl::StatusOr<Header> parse_header(const json& j) {
    if (!j.is_object()) return absl::InvalidArgumentError("message is not a JSON object");
    Header h;
    h.header_id = uint(j, "headerId");
    const auto ts = parse_wire_time(str(j, "timestamp"));
    if (!ts)
        return absl::InvalidArgumentError(
            absl::StrCat("timestamp '", str(j, "timestamp"), "' is not ISO 8601"));
    h.timestamp = *ts;
    h.vehicle.manufacturer = str(j, "manufacturer");
    h.vehicle.serial_number = str(j, "serialNumber");
    return h;
}

BlockingType parse_blocking(const std::string& s) {
    if (s == "NONE") return BlockingType::kNone;
    if (s == "SOFT") return BlockingType::kSoft;
    return BlockingType::kHard;
}

std::vector<Action> parse_actions(const json& list) {
    std::vector<Action> out;
    for (const auto& a : list) {
        if (!a.is_object()) continue;
        Action action{str(a, "actionType"),
                      str(a, "actionId"),
                      parse_blocking(str(a, "blockingType")),
                      {},
                      str(a, "actionDescription")};
        for (const auto& p : arr(a, "actionParameters")) {
            if (p.is_object() && p.contains("value"))
                action.parameters.push_back({str(p, "key"), p["value"]});
        }
        out.push_back(std::move(action));
    }
    return out;
}

std::vector<Reference> parse_references(const json& list) {
    std::vector<Reference> out;
    for (const auto& r : list) {
        if (r.is_object()) out.push_back({str(r, "referenceKey"), str(r, "referenceValue")});
    }
    return out;
}

ActionStatus parse_action_status(const std::string& s) {
    if (s == "INITIALIZING") return ActionStatus::kInitializing;
    if (s == "RUNNING") return ActionStatus::kRunning;
    if (s == "FINISHED") return ActionStatus::kFinished;
    if (s == "FAILED") return ActionStatus::kFailed;
    return ActionStatus::kWaiting;
}

}  // namespace

const json* Action::parameter(const std::string& key) const {
    for (const auto& p : parameters) {
        if (p.key == key) return &p.value;
    }
    return nullptr;
}

const char* to_string(ActionStatus s) {
    switch (s) {
        case ActionStatus::kWaiting:
            return "WAITING";
        case ActionStatus::kInitializing:
            return "INITIALIZING";
        case ActionStatus::kRunning:
            return "RUNNING";
        case ActionStatus::kFinished:
            return "FINISHED";
        case ActionStatus::kFailed:
            return "FAILED";
    }
    return "WAITING";
}

const char* to_string(ConnectionState s) {
    switch (s) {
        case ConnectionState::kOnline:
            return "ONLINE";
        case ConnectionState::kOffline:
            return "OFFLINE";
        case ConnectionState::kConnectionBroken:
            return "CONNECTIONBROKEN";
    }
    return "OFFLINE";
}

std::string Factsheet::text() const {
    const auto amount = [](const std::optional<double>& v, const char* unit) {
        return v ? absl::StrFormat("%.2f %s", *v, unit) : std::string("?");
    };
    return absl::StrFormat("series %s (%s, %s), max %s, max load %s, actions [%s]", series_name,
                           agv_kinematic, agv_class, amount(max_speed_mps, "m/s"),
                           amount(max_load_kg, "kg"), absl::StrJoin(actions, ","));
}

json to_json(const Order& o) {
    json j = header_json(o.header);
    j["orderId"] = o.order_id;
    j["orderUpdateId"] = o.order_update_id;
    json nodes = json::array();
    for (const auto& n : o.nodes) {
        json node = {{"nodeId", n.node_id},
                     {"sequenceId", n.sequence_id},
                     {"released", n.released},
                     {"actions", actions_json(n.actions)}};
        if (n.x_m && n.y_m) {
            json pos = {{"x", *n.x_m}, {"y", *n.y_m}, {"mapId", n.map_id}};
            if (n.theta_rad) pos["theta"] = *n.theta_rad;
            node["nodePosition"] = pos;
        }
        nodes.push_back(node);
    }
    json edges = json::array();
    for (const auto& e : o.edges) {
        json edge = {{"edgeId", e.edge_id},        {"sequenceId", e.sequence_id},
                     {"released", e.released},     {"startNodeId", e.start_node_id},
                     {"endNodeId", e.end_node_id}, {"actions", actions_json(e.actions)}};
        if (e.max_speed_mps) edge["maxSpeed"] = *e.max_speed_mps;
        edges.push_back(edge);
    }
    j["nodes"] = nodes;
    j["edges"] = edges;
    return j;
}

json to_json(const InstantActions& a) {
    json j = header_json(a.header);
    j["actions"] = actions_json(a.actions);
    return j;
}

json to_json(const State& s) {
    json j = header_json(s.header);
    j["orderId"] = s.order_id;
    j["orderUpdateId"] = s.order_update_id;
    j["lastNodeId"] = s.last_node_id;
    j["lastNodeSequenceId"] = s.last_node_sequence_id;
    json nodes = json::array();
    for (const auto& n : s.node_states) {
        nodes.push_back(
            {{"nodeId", n.node_id}, {"sequenceId", n.sequence_id}, {"released", n.released}});
    }
    json edges = json::array();
    for (const auto& e : s.edge_states) {
        edges.push_back(
            {{"edgeId", e.edge_id}, {"sequenceId", e.sequence_id}, {"released", e.released}});
    }
    j["nodeStates"] = nodes;
    j["edgeStates"] = edges;
    if (s.position) {
        j["agvPosition"] = {{"x", s.position->x_m},
                            {"y", s.position->y_m},
                            {"theta", s.position->theta_rad},
                            {"mapId", s.position->map_id},
                            {"positionInitialized", s.position->initialized}};
    }
    j["driving"] = s.driving;
    j["paused"] = s.paused;
    json actions = json::array();
    for (const auto& a : s.action_states) {
        json as = {{"actionId", a.action_id}, {"actionStatus", to_string(a.status)}};
        if (!a.action_type.empty()) as["actionType"] = a.action_type;
        if (!a.result_description.empty()) as["resultDescription"] = a.result_description;
        actions.push_back(as);
    }
    j["actionStates"] = actions;
    j["batteryState"] = {{"batteryCharge", s.battery_charge_pct}, {"charging", s.charging}};
    j["operatingMode"] = s.operating_mode;
    json errors = json::array();
    for (const auto& e : s.errors) {
        json err = {{"errorType", e.error_type},
                    {"errorLevel", e.level == ErrorLevel::kFatal ? "FATAL" : "WARNING"},
                    {"errorReferences", references_json(e.references)}};
        if (!e.description.empty()) err["errorDescription"] = e.description;
        errors.push_back(err);
    }
    j["errors"] = errors;
    json info = json::array();
    for (const auto& i : s.information) {
        json item = {{"infoType", i.info_type},
                     {"infoLevel", i.debug ? "DEBUG" : "INFO"},
                     {"infoReferences", references_json(i.references)}};
        if (!i.description.empty()) item["infoDescription"] = i.description;
        info.push_back(item);
    }
    j["information"] = info;
    j["safetyState"] = {{"eStop", s.e_stop_none ? "NONE" : "AUTOACK"}, {"fieldViolation", false}};
    return j;
}

json to_json(const Connection& c) {
    json j = header_json(c.header);
    j["connectionState"] = to_string(c.state);
    return j;
}

json visualization_json(const Header& header, const std::optional<AgvPosition>& position) {
    json j = header_json(header);
    if (position) {
        j["agvPosition"] = {{"x", position->x_m},
                            {"y", position->y_m},
                            {"theta", position->theta_rad},
                            {"mapId", position->map_id},
                            {"positionInitialized", position->initialized}};
    }
    return j;
}

absl::StatusOr<Order> parse_order(const json& j) {
    auto h = parse_header(j);
    if (!h.ok()) return h.status();
    Order o;
    o.header = *h;
    o.order_id = str(j, "orderId");
    o.order_update_id = uint(j, "orderUpdateId");
    if (o.order_id.empty()) return absl::InvalidArgumentError("order without an orderId");
    for (const auto& n : arr(j, "nodes")) {
        Node node{str(n, "nodeId"),
                  uint(n, "sequenceId"),
                  boolean(n, "released", false),
                  {},
                  {},
                  {},
                  {},
                  parse_actions(arr(n, "actions"))};
        if (auto p = n.find("nodePosition"); p != n.end() && p->is_object()) {
            node.x_m = num(*p, "x");
            node.y_m = num(*p, "y");
            if (p->contains("theta")) node.theta_rad = num(*p, "theta");
            node.map_id = str(*p, "mapId");
        }
        o.nodes.push_back(std::move(node));
    }
    for (const auto& e : arr(j, "edges")) {
        Edge edge{str(e, "edgeId"),
                  uint(e, "sequenceId"),
                  boolean(e, "released", false),
                  str(e, "startNodeId"),
                  str(e, "endNodeId"),
                  {},
                  parse_actions(arr(e, "actions"))};
        if (e.contains("maxSpeed")) edge.max_speed_mps = num(e, "maxSpeed");
        o.edges.push_back(std::move(edge));
    }
    if (o.nodes.empty())
        return absl::InvalidArgumentError(absl::StrCat("order ", o.order_id, " has no nodes"));
    return o;
}

absl::StatusOr<InstantActions> parse_instant_actions(const json& j) {
    auto h = parse_header(j);
    if (!h.ok()) return h.status();
    return InstantActions{*h, parse_actions(arr(j, "actions"))};
}

absl::StatusOr<State> parse_state(const json& j) {
    auto h = parse_header(j);
    if (!h.ok()) return h.status();
    State s;
    s.header = *h;
    s.order_id = str(j, "orderId");
    s.order_update_id = uint(j, "orderUpdateId");
    s.last_node_id = str(j, "lastNodeId");
    s.last_node_sequence_id = uint(j, "lastNodeSequenceId");
    for (const auto& n : arr(j, "nodeStates")) {
        s.node_states.push_back(
            {str(n, "nodeId"), uint(n, "sequenceId"), boolean(n, "released", false)});
    }
    for (const auto& e : arr(j, "edgeStates")) {
        s.edge_states.push_back(
            {str(e, "edgeId"), uint(e, "sequenceId"), boolean(e, "released", false)});
    }
    if (auto p = j.find("agvPosition"); p != j.end() && p->is_object()) {
        s.position = AgvPosition{num(*p, "x"), num(*p, "y"), num(*p, "theta"), str(*p, "mapId"),
                                 boolean(*p, "positionInitialized", false)};
    }
    s.driving = boolean(j, "driving");
    s.paused = boolean(j, "paused");
    for (const auto& a : arr(j, "actionStates")) {
        s.action_states.push_back({str(a, "actionId"), str(a, "actionType"),
                                   parse_action_status(str(a, "actionStatus")),
                                   str(a, "resultDescription")});
    }
    if (auto b = j.find("batteryState"); b != j.end() && b->is_object()) {
        s.battery_charge_pct = num(*b, "batteryCharge");
        s.charging = boolean(*b, "charging");
    }
    s.operating_mode = str(j, "operatingMode", "AUTOMATIC");
    for (const auto& e : arr(j, "errors")) {
        s.errors.push_back(
            {str(e, "errorType"),
             str(e, "errorLevel") == "FATAL" ? ErrorLevel::kFatal : ErrorLevel::kWarning,
             str(e, "errorDescription"), parse_references(arr(e, "errorReferences"))});
    }
    for (const auto& i : arr(j, "information")) {
        s.information.push_back({str(i, "infoType"), str(i, "infoDescription"),
                                 parse_references(arr(i, "infoReferences")),
                                 str(i, "infoLevel") == "DEBUG"});
    }
    if (auto safety = j.find("safetyState"); safety != j.end() && safety->is_object()) {
        s.e_stop_none = str(*safety, "eStop", "NONE") == "NONE";
    }
    return s;
}

absl::StatusOr<Connection> parse_connection(const json& j) {
    auto h = parse_header(j);
    if (!h.ok()) return h.status();
    const auto state = str(j, "connectionState");
    Connection c{*h, ConnectionState::kOffline};
    if (state == "ONLINE") {
        c.state = ConnectionState::kOnline;
    } else if (state == "CONNECTIONBROKEN") {
        c.state = ConnectionState::kConnectionBroken;
    } else if (state != "OFFLINE") {
        return absl::InvalidArgumentError(absl::StrCat(
            "connectionState '", state, "' is not ONLINE, OFFLINE or CONNECTIONBROKEN"));
    }
    return c;
}

absl::StatusOr<Factsheet> parse_factsheet(const json& j) {
    if (!j.is_object()) return absl::InvalidArgumentError("factsheet is not a JSON object");
    Factsheet f;
    std::string problem;  // the first field beyond the server's limits
    const auto text = [&](const json& o, const char* key, const std::string& where) {
        std::string s = str(o, key);
        if (s.size() > kFactsheetMaxTextBytes && problem.empty()) {
            problem = absl::StrCat(where, " is ", s.size(), " bytes; at most ",
                                    kFactsheetMaxTextBytes, " are kept");
        }
        return s;
    };
    const auto amount = [&](const json& o, const char* key,
                            const std::string& where) -> std::optional<double> {
        auto it = o.find(key);
        if (it == o.end() || !it->is_number()) return std::nullopt;
        const double v = it->get<double>();
        if (!std::isfinite(v) && problem.empty()) problem = where + " is not finite";
        return v;
    };
    const auto list = [&](const json& items, const std::string& where, auto read) {
        std::vector<std::string> out;
        if (items.size() > kFactsheetMaxEntries && problem.empty()) {
            problem = absl::StrCat(where, " holds ", items.size(), " entries; at most ",
                                    kFactsheetMaxEntries, " are kept");
        }
        for (std::size_t i = 0; i < items.size() && i < kFactsheetMaxEntries; ++i) {
            if (auto s = read(items[i], absl::StrCat(where, "[", i, "]"))) out.push_back(*s);
        }
        return out;
    };
    const auto plain = [&](const json& e, const std::string& where) -> std::optional<std::string> {
        if (!e.is_string()) return std::nullopt;
        std::string s = e.get<std::string>();
        if (s.size() > kFactsheetMaxTextBytes && problem.empty()) {
            problem = absl::StrCat(where, " is ", s.size(), " bytes; at most ",
                                    kFactsheetMaxTextBytes, " are kept");
        }
        return s;
    };
    f.version = text(j, "version", "version");
    f.manufacturer = text(j, "manufacturer", "manufacturer");
    f.serial_number = text(j, "serialNumber", "serialNumber");
    if (auto t = j.find("typeSpecification"); t != j.end() && t->is_object()) {
        f.series_name = text(*t, "seriesName", "typeSpecification.seriesName");
        f.series_description =
            text(*t, "seriesDescription", "typeSpecification.seriesDescription");
        f.agv_kinematic = text(*t, "agvKinematic", "typeSpecification.agvKinematic");
        f.agv_class = text(*t, "agvClass", "typeSpecification.agvClass");
        f.max_load_kg = amount(*t, "maxLoadMass", "typeSpecification.maxLoadMass");
        f.localization_types = list(arr(*t, "localizationTypes"),
                                    "typeSpecification.localizationTypes", plain);
        f.navigation_types =
            list(arr(*t, "navigationTypes"), "typeSpecification.navigationTypes", plain);
    }
    if (auto p = j.find("physicalParameters"); p != j.end() && p->is_object())
        f.max_speed_mps = amount(*p, "speedMax", "physicalParameters.speedMax");
    if (auto p = j.find("protocolFeatures"); p != j.end() && p->is_object()) {
        f.actions = list(arr(*p, "agvActions"), "protocolFeatures.agvActions",
                         [&](const json& a, const std::string& where) -> std::optional<std::string> {
                             if (!a.is_object()) return std::nullopt;
                             auto type = a.find("actionType");
                             if (type == a.end()) return std::nullopt;
                             return plain(*type, where + ".actionType");
                         });
    }
    if (!problem.empty()) return absl::InvalidArgumentError("factsheet: " + problem);
    return f;
}

}  // namespace roomwise::vda5050
