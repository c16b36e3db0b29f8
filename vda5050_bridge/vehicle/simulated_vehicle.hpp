#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "domain/geometry.hpp"
#include "domain/time.hpp"
#include "nlohmann/json.hpp"
#include "robot_agent/battery_model.hpp"
#include "robot_agent/door_sensing.hpp"
#include "robot_agent/motion.hpp"
#include "vda5050_bridge/messages.hpp"

namespace roomwise::vda5050 {

/// What a simulated vehicle is, immutable for its run.
struct SimulatedVehicleConfig {
    VehicleId id;
    agent::MotionLimits motion{1.0, 1.5};
    agent::BatteryModel battery;
    agent::DoorSensingConfig sensing;
    std::string map_id = "roomwise";
    /// An order's first node must be this close to the vehicle (VDA 5050 6.6.3: the vehicle
    /// must be on or near the first node).
    double accept_distance_m = 2.0;
    double charge_pct_per_s = 2.0;
    /// The factsheet's maxLoadMass: nominal, the simulation carries no load.
    double max_load_kg = 10.0;
    /// How long a door seen while driving stays in state.information.
    domain::Seconds info_keep{10.0};
    domain::Seconds max_substep{0.1};
};

/// A VDA 5050 vehicle in simulation (pure: no broker, no clock): it takes orders and order
/// updates (stitching at the last base node, driving only over released nodes), instant actions
/// (cancelOrder, stopCharging, factsheetRequest, startPause/stopPause), runs the senseDoor and
/// startCharging node actions, and senses doors while it drives. Motion, battery and door
/// sensing are the agent's (robot_agent/: TrajectoryFollower, BatteryModel, DoorSensing).
class SimulatedVehicle {
public:
    SimulatedVehicle(SimulatedVehicleConfig config, domain::Pose2 start, double battery_pct);

    void on_order(const Order& order, domain::Timestamp now);
    void on_instant_actions(const InstantActions& actions, domain::Timestamp now);
    /// The simulator's latest door broadcast (door id -> reading).
    void set_doors(std::vector<agent::DoorReading> doors);
    void clear_doors() { doors_.clear(); }
    void step(domain::Seconds dt, domain::Timestamp now);

    /// The state message now (header filled by the caller).
    [[nodiscard]] State state(Header header) const;
    /// The vehicle's factsheet (section 6.15), schema-valid: speedMax and angularSpeedMax are
    /// the motion limits it drives with.
    [[nodiscard]] nlohmann::json factsheet(Header header) const;
    /// Something happened that the spec wants a state message for (order accepted, node
    /// traversed, action state changed, error); reading clears it.
    [[nodiscard]] bool take_event();
    [[nodiscard]] bool take_factsheet_request();

    [[nodiscard]] const domain::Pose2& pose() const { return follower_.pose(); }
    [[nodiscard]] double battery_pct() const { return battery_pct_; }
    [[nodiscard]] bool driving() const;
    [[nodiscard]] const std::string& order_id() const { return order_id_; }

private:
    void reject(const std::string& error_type, const std::string& description, const Order& order);
    void traverse(std::size_t index, domain::Timestamp now);
    void run_action(const Action& action, const Node& node, domain::Timestamp now);
    void set_action(const std::string& action_id, const std::string& type, ActionStatus status,
                    const std::string& result = "");
    void replan_route();
    void sense(domain::Timestamp now);
    [[nodiscard]] std::size_t released_end() const;

    SimulatedVehicleConfig config_;
    agent::TrajectoryFollower follower_;
    double battery_pct_;
    agent::DoorSensing sensing_;
    std::map<int, agent::DoorReading> doors_;

    std::string order_id_;
    uint32_t order_update_id_ = 0;
    std::vector<Node> nodes_;
    std::vector<Edge> edges_;
    std::size_t next_node_ = 0;   ///< index into nodes_ of the next node to reach
    std::size_t route_base_ = 0;  ///< nodes_ index of the follower's first waypoint
    std::string last_node_id_;
    uint32_t last_node_sequence_id_ = 0;
    bool stopped_ = false;  ///< a blocking failure: waits for cancelOrder
    bool paused_ = false;
    bool charging_ = false;
    std::vector<ActionState> action_states_;
    std::vector<VehicleError> errors_;
    struct Seen {
        agent::DoorObservation observation;
        domain::Timestamp until;
    };
    std::vector<Seen> seen_;
    bool event_ = true;
    bool factsheet_requested_ = false;
};

}  // namespace roomwise::vda5050
