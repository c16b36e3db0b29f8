#pragma once

#include <string>

#include "absl/status/status.h"
#include "domain/time.hpp"

namespace roomwise::sim {

/// Thesis Figure 4.8 (the StationStatus of common.proto without RESERVED, which the server sets).
enum class StationState { kFree, kCharging, kChargingFinished };

struct ChargingStationConfig {
    /// Charging speed, percent per simulated second (default: 0 -> 100 % in 30 minutes).
    double rate_pct_per_s = 100.0 / 1800.0;
};

/// What the station reports (charging_stations table via UpdateChargingStation).
struct StationSnapshot {
    int id = 0;
    StationState state = StationState::kFree;
    std::string robot_id;
    double battery_pct = 0.0;
    double remaining_s = 0.0;
};

/// One charging-station node (thesis 4.3.3): Free -> Charging when a robot announces itself
/// (Figure 4.10), the scheduled charging event raises its battery and lowers the remaining time
/// (Figure 4.9), ChargingFinished at the target, Free again when the robot leaves.
class ChargingStation {
public:
    ChargingStation(int id, ChargingStationConfig config) : config_(config) { snapshot_.id = id; }

    /// A robot arrives with `battery_pct` and wants `charge_to_pct`. Only from Free; a robot
    /// already at or above its target goes straight to ChargingFinished.
    [[nodiscard]] absl::Status start(const std::string& robot_id, double battery_pct, double charge_to_pct);
    /// The charging event over `dt` simulated seconds. Returns true when this step finished the
    /// charge (Charging -> ChargingFinished).
    bool step(domain::Seconds dt);
    /// The robot leaves: Charging or ChargingFinished -> Free. Fails for another robot.
    [[nodiscard]] absl::Status leave(const std::string& robot_id);

    [[nodiscard]] const StationSnapshot& snapshot() const { return snapshot_; }
    [[nodiscard]] StationState state() const { return snapshot_.state; }
    [[nodiscard]] double charge_to_pct() const { return charge_to_pct_; }

private:
    ChargingStationConfig config_;
    StationSnapshot snapshot_;
    double charge_to_pct_ = 100.0;
};

[[nodiscard]] const char* to_string(StationState s);

}  // namespace roomwise::sim
