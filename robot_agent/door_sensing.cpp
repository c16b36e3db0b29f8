#include "robot_agent/door_sensing.hpp"

namespace roomwise::agent {

std::vector<DoorObservation> DoorSensing::observe(common::Point robot, common::Timestamp now,
                                                  const std::map<int, DoorReading>& doors) {
    // Called every control step of every robot (500 in one agent process: issue 19), where a
    // profile found std::hypot and the track lookups the agent's hottest code: compare squared
    // distances, and walk the tracks alongside the doors (both ordered by id), so an existing
    // track is found at the hint in constant time.
    const double range2 = config_.range_m * config_.range_m;
    std::vector<DoorObservation> out;
    auto hint = tracks_.begin();
    for (const auto& [id, reading] : doors) {
        hint = tracks_.try_emplace(hint, id);
        auto& track = hint->second;
        ++hint;
        const double dx = robot.x_m - reading.position.x_m;
        const double dy = robot.y_m - reading.position.y_m;
        const bool in_range = dx * dx + dy * dy <= range2;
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
