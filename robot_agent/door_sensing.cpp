#include "robot_agent/door_sensing.hpp"

namespace roomwise::agent {

std::vector<DoorObservation> DoorSensing::observe(common::Point robot, common::Timestamp now,
                                                  const std::map<int, DoorReading>& doors) {
    std::vector<DoorObservation> out;
    for (const auto& [id, reading] : doors) {
        auto& track = tracks_[id];
        const bool in_range = common::distance_m(robot, reading.position) <= config_.range_m;
        if (!in_range) {
            track.in_range = false;
            continue;
        }
        const bool entered = !track.in_range;
        const bool changed = !entered && reading.open != track.last_open;
        const bool stale = !entered && common::Seconds(now - track.last_measured) >= config_.remeasure_after;
        track.in_range = true;
        if (entered || changed || stale) {
            track.last_open = reading.open;
            track.last_measured = now;
            out.push_back({id, now, reading.open});
        }
    }
    return out;
}

}  // namespace roomwise::agent
