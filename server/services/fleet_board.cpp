#include "services/fleet_board.hpp"

#include <algorithm>

namespace roomwise::services {

void FleetBoard::free_at(const domain::RobotId& robot, domain::Point2 where,
                         domain::Timestamp free_at) {
    std::lock_guard lock(mu_);
    robots_[robot] = domain::RobotAvailability{robot, where, free_at};
}

void FleetBoard::away(const domain::RobotId& robot) {
    std::lock_guard lock(mu_);
    robots_.erase(robot);
}

std::vector<domain::RobotAvailability> FleetBoard::others(const domain::RobotId& requester,
                                                          domain::Timestamp now) const {
    std::vector<domain::RobotAvailability> out;
    {
        std::lock_guard lock(mu_);
        out.reserve(robots_.size());
        for (const auto& [id, r] : robots_) {
            if (id == requester || r.free_at + grace_ < now) continue;
            out.push_back(r);
        }
    }
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& b) { return a.robot_id < b.robot_id; });
    return out;
}

std::size_t FleetBoard::size() const {
    std::lock_guard lock(mu_);
    return robots_.size();
}

}  // namespace roomwise::services
