#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "domain/geometry.hpp"
#include "domain/robot_availability.hpp"
#include "domain/task.hpp"
#include "domain/time.hpp"

namespace roomwise::services {

/// When and where each robot this dispatcher answered will next be free, for the expected
/// policy's fleet assignment (allocator::FleetAssignmentConfig; docs/cost-model.md,
/// "Fleet-level assignment"): a robot told to idle is free where it stands when it asks again,
/// a robot handed work at the last goal of it, at its expected arrival there; a robot sent to
/// charge is left out (it is away for long). Fed by the dispatcher's own answers: derived
/// state, per server (with several servers each knows the robots it answered), in memory.
/// An entry more than `grace` past its free time is dropped (the robot left, or is late
/// enough that the forecast is worth nothing). Thread-safe.
class FleetBoard final {
public:
    explicit FleetBoard(domain::Duration grace = std::chrono::seconds(120)) : grace_(grace) {}

    /// `robot` will be free at `where` at `free_at`.
    void free_at(const domain::RobotId& robot, domain::Point2 where, domain::Timestamp free_at);
    /// `robot` is not available for the foreseeable future (charging).
    void away(const domain::RobotId& robot);

    /// Every robot but `requester` whose entry is still current at `now`, by robot id.
    [[nodiscard]] std::vector<domain::RobotAvailability> others(const domain::RobotId& requester,
                                                                domain::Timestamp now) const;
    [[nodiscard]] std::size_t size() const;

private:
    domain::Duration grace_;
    mutable std::mutex mu_;
    std::unordered_map<domain::RobotId, domain::RobotAvailability> robots_;
};

}  // namespace roomwise::services
