#include "robot_agent/door_sensing.hpp"

namespace roomwise::agent {

void DoorSensing::check(int id, domain::Point2 position, bool open, Track& track,
                        domain::Point2 robot, domain::Timestamp now,
                        std::vector<DoorObservation>& out) const {
    const double range2 = config_.range_m * config_.range_m;
    const double dx = robot.x_m - position.x_m;
    const double dy = robot.y_m - position.y_m;
    const bool in_range = dx * dx + dy * dy <= range2;
    if (!in_range) {
        track.in_range = false;
        return;
    }
    const bool entered = !track.in_range;
    const bool changed = !entered && open != track.last_open;
    const bool stale = !entered && domain::Seconds(now - track.last_measured) >= config_.remeasure_after;
    track.in_range = true;
    if (entered || changed || stale) {
        track.last_open = open;
        track.last_measured = now;
        out.push_back({id, now, open});
    }
}

std::vector<DoorObservation> DoorSensing::check_all(domain::Point2 robot, domain::Timestamp now,
                                                    const std::map<int, DoorReading>& doors,
                                                    std::vector<Near>* near) {
    // Called every control step of every robot (500 in one agent process: issue 19), where a
    // profile found std::hypot and the track lookups the agent's hottest code: compare squared
    // distances, and walk the tracks alongside the doors (both ordered by id), so an existing
    // track is found at the hint in constant time.
    const double near_m = config_.range_m + kNearSlackM;
    std::vector<DoorObservation> out;
    if (near) near->clear();
    auto hint = tracks_.begin();
    for (const auto& [id, reading] : doors) {
        hint = tracks_.try_emplace(hint, id);
        auto& track = hint->second;
        ++hint;
        check(id, reading.position, reading.open, track, robot, now, out);
        if (near) {
            const double dx = robot.x_m - reading.position.x_m;
            const double dy = robot.y_m - reading.position.y_m;
            if (dx * dx + dy * dy <= near_m * near_m) {
                near->push_back({id, reading.position, reading.open});
            }
        }
    }
    return out;
}

std::vector<DoorObservation> DoorSensing::observe(domain::Point2 robot, domain::Timestamp now,
                                                  const std::map<int, DoorReading>& doors) {
    near_valid_ = false;  // the doors may be another broadcast's than the numbered ones
    return check_all(robot, now, doors, nullptr);
}

std::vector<DoorObservation> DoorSensing::observe(domain::Point2 robot, domain::Timestamp now,
                                                  const std::map<int, DoorReading>& doors,
                                                  std::uint64_t generation) {
    // Within slack - margin of the last full check, every door not near then is farther than
    // range + margin now (triangle inequality); the margin covers the rounding of the squared
    // comparison, so such a door is out of range exactly as check() would find it.
    constexpr double kMarginM = 1e-6;
    constexpr double kReach = kNearSlackM - kMarginM;
    const double mx = robot.x_m - near_at_.x_m;
    const double my = robot.y_m - near_at_.y_m;
    if (near_valid_ && generation == near_generation_ && mx * mx + my * my <= kReach * kReach) {
        std::vector<DoorObservation> out;
        for (const auto& n : near_) {
            // Every door of the broadcast got a track at the full check.
            check(n.door_id, n.position, n.open, tracks_[n.door_id], robot, now, out);
        }
        return out;
    }
    auto out = check_all(robot, now, doors, &near_);
    near_valid_ = true;
    near_generation_ = generation;
    near_at_ = robot;
    return out;
}

}  // namespace roomwise::agent
