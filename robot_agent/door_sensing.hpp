#pragma once

#include <map>
#include <vector>

#include "common/geometry.hpp"
#include "common/time.hpp"

namespace roomwise::agent {

/// One door of the simulator's broadcast (thesis table 4.1).
struct DoorReading {
    int door_id = 0;
    common::Point position;
    bool open = false;
    common::Timestamp timestamp;
};

/// A measurement to forward (thesis table 4.4), before it gets an id.
struct DoorObservation {
    int door_id = 0;
    common::Timestamp measured_at;
    bool open = false;
};

struct DoorSensingConfig {
    double range_m = 1.5;
    /// While the robot stays in range: measure again after this long (simulated).
    common::Seconds remeasure_after{60.0};
};

/// Turns the door broadcast into measurements the way a robot's sensor would see them: a door
/// is measured when the robot comes within range, again when its state changes while in range,
/// and again every remeasure_after while the robot stays; never twice per broadcast otherwise.
class DoorSensing {
public:
    explicit DoorSensing(DoorSensingConfig config) : config_(config) {}

    /// Observe at `robot` and `now` with the latest broadcast `doors` (by door id).
    [[nodiscard]] std::vector<DoorObservation> observe(common::Point robot, common::Timestamp now,
                                                       const std::map<int, DoorReading>& doors);

    [[nodiscard]] const DoorSensingConfig& config() const { return config_; }

private:
    struct Track {
        bool in_range = false;
        bool last_open = false;
        common::Timestamp last_measured;
    };
    DoorSensingConfig config_;
    std::map<int, Track> tracks_;
};

}  // namespace roomwise::agent
