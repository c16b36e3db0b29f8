#pragma once

namespace roomwise::domain {

/// Weights of thesis eq. 3.2 (execute tasks). Sign convention and units: docs/cost-model.md.
struct ExecuteWeights {
    double battery = 1.0;       ///< per percent of battery per goal (B/n)
    double waiting = 0.01;      ///< per second the task has waited (favourable: lowers the cost)
    double possibility = 10.0;  ///< per unit of the product of door open possibilities (favourable)
    double priority = 2.0;      ///< per priority level (favourable)
    double threshold = 20.0;    ///< only tasks whose cost is below this are offered
};

/// Weights of thesis eq. 3.3 (gather environment information tasks, one per door).
struct DoorWeights {
    double battery = 1.0;       ///< per percent of battery
    double time = 0.001;        ///< per second since the door's last update (favourable)
    double possibility = 0.0;   ///< per unit of open possibility
    double is_used = 1000.0;    ///< added when another robot is already heading to the door
};

/// Weights of thesis eq. 3.4 (charging stations).
struct StationWeights {
    double battery = 1.0;  ///< per percent of battery
    double time = 0.05;    ///< per second until the station is free
};

/// Thresholds of the decision (thesis 4.3.1).
struct Thresholds {
    double charging_battery_pct = 10.0;  ///< below this a robot is sent to charge
    double reserve_battery_pct = 10.0;   ///< battery that must remain to reach a station afterwards
    double charge_target_pct = 100.0;    ///< charge until this level
    bool gather_enabled = true;          ///< create gather tasks when nothing is worth doing
};

/// Everything the cost model is tuned by; stored in the weight tables, changeable at run time.
struct CostModel {
    ExecuteWeights execute;
    DoorWeights door;
    StationWeights station;
    Thresholds thresholds;
};

}  // namespace roomwise::domain
