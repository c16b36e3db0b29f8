#include "vda5050_bridge/vehicle/simulated_vehicle.hpp"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "vda5050_bridge/door_actions.hpp"
#include "vda5050_bridge/version.hpp"
#include "vda5050_bridge/wire_time.hpp"
#include "domain/time.hpp"

namespace roomwise::vda5050 {

SimulatedVehicle::SimulatedVehicle(SimulatedVehicleConfig config, domain::Pose2 start,
                                   double battery_pct)
    : config_(std::move(config)),
      follower_(config_.motion, start),
      battery_pct_(std::clamp(battery_pct, 0.0, 100.0)),
      sensing_(config_.sensing) {}

void SimulatedVehicle::set_doors(std::vector<agent::DoorReading> doors) {
    doors_.clear();
    for (auto& d : doors) doors_[d.door_id] = d;
}

bool SimulatedVehicle::driving() const { return !follower_.done() && !stopped_ && !paused_; }

std::size_t SimulatedVehicle::released_end() const {
    std::size_t end = 0;
    while (end < nodes_.size() && nodes_[end].released) ++end;
    return end;
}

void SimulatedVehicle::reject(const std::string& error_type, const std::string& description,
                              const Order& order) {
    errors_.push_back(
        {error_type,
         ErrorLevel::kWarning,
         description,
         {{"orderId", order.order_id}, {"orderUpdateId", std::to_string(order.order_update_id)}}});
    event_ = true;
}

void SimulatedVehicle::set_action(const std::string& action_id, const std::string& type,
                                  ActionStatus status, const std::string& result) {
    for (auto& a : action_states_) {
        if (a.action_id == action_id) {
            if (a.status != status || a.result_description != result) event_ = true;
            a.status = status;
            a.result_description = result;
            return;
        }
    }
    action_states_.push_back({action_id, type, status, result});
    event_ = true;
}

void SimulatedVehicle::replan_route() {
    std::vector<domain::Point2> points;
    const auto end = released_end();
    for (std::size_t i = next_node_; i < end; ++i) {
        const auto& n = nodes_[i];
        points.push_back(n.x_m && n.y_m ? domain::Point2{*n.x_m, *n.y_m}
                                        : follower_.pose().position());
    }
    route_base_ = next_node_;
    follower_.set_route(std::move(points));
}

void SimulatedVehicle::on_order(const Order& order, domain::Timestamp now) {
    if (order.order_id == order_id_ && !order_id_.empty()) {
        if (order.order_update_id <= order_update_id_) {
            if (order.order_update_id < order_update_id_) {
                reject("orderUpdateError",
                       absl::StrCat("orderUpdateId ", order.order_update_id, " is older than ",
                                    order_update_id_),
                       order);
            }
            return;  // the same update again: discarded (6.6.1)
        }
        // An update starts at the last base node of what the vehicle has.
        const auto end = released_end();
        if (end == 0 || order.nodes.front().node_id != nodes_[end - 1].node_id ||
            order.nodes.front().sequence_id != nodes_[end - 1].sequence_id) {
            reject("orderUpdateError", "the update does not start at the last base node", order);
            return;
        }
        nodes_.resize(end);
        edges_.erase(std::remove_if(
                         edges_.begin(), edges_.end(),
                         [&](const Edge& e) { return e.sequence_id > nodes_.back().sequence_id; }),
                     edges_.end());
        nodes_.insert(nodes_.end(), order.nodes.begin() + 1, order.nodes.end());
        edges_.insert(edges_.end(), order.edges.begin(), order.edges.end());
        for (auto it = order.nodes.begin() + 1; it != order.nodes.end(); ++it) {
            for (const auto& a : it->actions)
                set_action(a.action_id, a.action_type, ActionStatus::kWaiting);
        }
        order_update_id_ = order.order_update_id;
        event_ = true;
        if (!stopped_) replan_route();
        return;
    }
    if (next_node_ < nodes_.size() && !stopped_) {
        reject("orderError", absl::StrCat("order ", order_id_, " is still running"), order);
        return;
    }
    const auto& first = order.nodes.front();
    if (first.x_m && first.y_m &&
        domain::distance_m({*first.x_m, *first.y_m}, follower_.pose().position()) >
            config_.accept_distance_m) {
        reject("noRouteError",
               absl::StrCat("the first node ", first.node_id, " is more than ",
                            config_.accept_distance_m, " m away"),
               order);
        return;
    }
    order_id_ = order.order_id;
    order_update_id_ = order.order_update_id;
    nodes_ = order.nodes;
    edges_ = order.edges;
    action_states_.clear();
    errors_.clear();
    stopped_ = false;
    for (const auto& n : nodes_) {
        for (const auto& a : n.actions)
            set_action(a.action_id, a.action_type, ActionStatus::kWaiting);
    }
    next_node_ = 0;
    event_ = true;
    traverse(0, now);  // the vehicle is at the first node
    if (!stopped_) replan_route();
}

void SimulatedVehicle::on_instant_actions(const InstantActions& actions,
                                          domain::Timestamp /*now*/) {
    for (const auto& a : actions.actions) {
        if (a.action_type == "cancelOrder") {
            follower_.stop();
            for (auto& s : action_states_) {
                if (s.status != ActionStatus::kFinished && s.status != ActionStatus::kFailed)
                    s.status = ActionStatus::kFailed;
            }
            nodes_.resize(std::min(next_node_, nodes_.size()));
            edges_.clear();
            next_node_ = nodes_.size();
            stopped_ = false;
            errors_.clear();
            set_action(a.action_id, a.action_type, ActionStatus::kFinished);
        } else if (a.action_type == "stopCharging") {
            charging_ = false;
            set_action(a.action_id, a.action_type, ActionStatus::kFinished);
        } else if (a.action_type == "factsheetRequest") {
            factsheet_requested_ = true;
            set_action(a.action_id, a.action_type, ActionStatus::kFinished);
        } else if (a.action_type == "startPause" || a.action_type == "stopPause") {
            paused_ = a.action_type == "startPause";
            set_action(a.action_id, a.action_type, ActionStatus::kFinished);
        } else {
            set_action(a.action_id, a.action_type, ActionStatus::kFailed,
                       "unsupported instant action");
        }
    }
}

void SimulatedVehicle::traverse(std::size_t index, domain::Timestamp now) {
    if (index >= nodes_.size()) return;
    const Node node = nodes_[index];
    last_node_id_ = node.node_id;
    last_node_sequence_id_ = node.sequence_id;
    next_node_ = index + 1;
    edges_.erase(std::remove_if(edges_.begin(), edges_.end(),
                                [&](const Edge& e) { return e.sequence_id < node.sequence_id; }),
                 edges_.end());
    event_ = true;
    for (const auto& a : node.actions) {
        run_action(a, node, now);
        if (stopped_) break;
    }
}

void SimulatedVehicle::run_action(const Action& action, const Node& node, domain::Timestamp now) {
    if (const auto door = sensed_door(action)) {
        sense(now);
        auto it = doors_.find(*door);
        // Without a broadcast the vehicle cannot see the door: like the agent, it goes in.
        const bool open = it == doors_.end() || it->second.open;
        if (open || !fails_if_closed(action)) {
            set_action(action.action_id, action.action_type, ActionStatus::kFinished,
                       open ? "open" : "closed");
            return;
        }
        set_action(action.action_id, action.action_type, ActionStatus::kFailed, "closed");
        errors_.push_back(
            {kDoorClosedError,
             ErrorLevel::kFatal,
             absl::StrCat("door ", *door, " is closed"),
             {{"nodeId", node.node_id}, {"actionId", action.action_id}, {"orderId", order_id_}}});
        follower_.stop();
        stopped_ = true;
        return;
    }
    if (action.action_type == "startCharging") {
        charging_ = true;
        set_action(action.action_id, action.action_type, ActionStatus::kFinished, "charging");
        return;
    }
    // Other node actions (pick, drop, ...) have nothing to do in this simulation.
    set_action(action.action_id, action.action_type, ActionStatus::kFinished);
}

void SimulatedVehicle::sense(domain::Timestamp now) {
    for (const auto& o : sensing_.observe(follower_.pose().position(), now, doors_)) {
        seen_.push_back({o, domain::add(now, config_.info_keep)});
        event_ = true;
    }
}

void SimulatedVehicle::step(domain::Seconds dt, domain::Timestamp now) {
    domain::Seconds left = dt;
    while (left.count() > 1e-12) {
        const domain::Seconds sub = std::min(left, config_.max_substep);
        left -= sub;
        const auto at = domain::add(now, -left);
        if (charging_)
            battery_pct_ = std::min(100.0, battery_pct_ + config_.charge_pct_per_s * sub.count());
        domain::Seconds move_left = sub;
        while (driving() && battery_pct_ > 0.0 && move_left.count() > 1e-12) {
            const auto before = follower_.next_index();
            const auto moved = follower_.step(move_left);
            move_left -= moved.used;
            battery_pct_ = std::max(0.0, battery_pct_ - config_.battery.drain_pct(
                                                            moved.distance_m, moved.rotation_rad));
            for (auto i = before; i < follower_.next_index() && !stopped_; ++i)
                traverse(route_base_ + i, at);
            if (moved.used.count() <= 0.0 && !moved.reached_waypoint) break;
        }
        sense(at);
    }
    const auto was = seen_.size();
    seen_.erase(
        std::remove_if(seen_.begin(), seen_.end(), [&](const Seen& s) { return s.until < now; }),
        seen_.end());
    if (seen_.size() != was) event_ = true;
}

State SimulatedVehicle::state(Header header) const {
    State s;
    s.header = std::move(header);
    s.order_id = order_id_;
    s.order_update_id = order_update_id_;
    s.last_node_id = last_node_id_;
    s.last_node_sequence_id = last_node_sequence_id_;
    for (std::size_t i = next_node_; i < nodes_.size(); ++i) {
        s.node_states.push_back({nodes_[i].node_id, nodes_[i].sequence_id, nodes_[i].released});
    }
    for (const auto& e : edges_) {
        if (e.sequence_id > last_node_sequence_id_)
            s.edge_states.push_back({e.edge_id, e.sequence_id, e.released});
    }
    const auto& p = follower_.pose();
    s.position = AgvPosition{p.x_m, p.y_m, p.yaw_rad, config_.map_id, true};
    s.driving = driving();
    s.paused = paused_;
    s.action_states = action_states_;
    s.battery_charge_pct = battery_pct_;
    s.charging = charging_;
    s.errors = errors_;
    for (const auto& seen : seen_) s.information.push_back(door_state_info(seen.observation));
    return s;
}

nlohmann::json SimulatedVehicle::factsheet(Header header) const {
    using nlohmann::json;
    const auto action = [](const char* type, const char* description, json scopes, json params) {
        return json{{"actionType", type},
                    {"actionDescription", description},
                    {"actionScopes", scopes},
                    {"actionParameters", params}};
    };
    return json{
        {"headerId", header.header_id},
        {"timestamp", format_wire_time(header.timestamp)},
        {"version", kProtocolVersion},
        {"manufacturer", config_.id.manufacturer},
        {"serialNumber", config_.id.serial_number},
        {"typeSpecification",
         {{"seriesName", "roomwise-sim"},
          {"seriesDescription", "Roomwise simulated office robot"},
          {"agvKinematic", "DIFF"},
          {"agvClass", "CARRIER"},
          {"maxLoadMass", config_.max_load_kg},
          {"localizationTypes", {"NATURAL"}},
          {"navigationTypes", {"AUTONOMOUS"}}}},
        {"physicalParameters",
         {{"speedMin", 0.0},
          {"speedMax", config_.motion.speed_mps},
          {"angularSpeedMax", config_.motion.turn_rate_radps},
          {"accelerationMax", 1.0},
          {"decelerationMax", 1.0},
          {"heightMax", 1.0},
          {"width", 0.5},
          {"length", 0.5}}},
        {"protocolLimits",
         {{"maxStringLens", json::object()},
          {"maxArrayLens", json::object()},
          {"timing",
           {{"minOrderInterval", 0.1}, {"minStateInterval", 0.1}, {"defaultStateInterval", 1.0}}}}},
        {"protocolFeatures",
         {{"optionalParameters", json::array()},
          {"agvActions",
           {action(kSenseDoorAction, "sense whether a door is open", {"NODE"},
                   {{{"key", "doorId"}, {"valueDataType", "INTEGER"}},
                    {{"key", "failIfClosed"}, {"valueDataType", "BOOL"}, {"isOptional", true}}}),
            action("startCharging", "charge at the node", {"NODE", "INSTANT"}, json::array()),
            action("stopCharging", "stop charging", {"NODE", "INSTANT"}, json::array()),
            action("cancelOrder", "cancel the order", {"INSTANT"}, json::array()),
            action("factsheetRequest", "publish the factsheet", {"INSTANT"}, json::array())}}}},
        {"agvGeometry", json::object()},
        {"loadSpecification", json::object()},
    };
}

bool SimulatedVehicle::take_event() {
    const bool e = event_;
    event_ = false;
    return e;
}

bool SimulatedVehicle::take_factsheet_request() {
    const bool r = factsheet_requested_;
    factsheet_requested_ = false;
    return r;
}

}  // namespace roomwise::vda5050
