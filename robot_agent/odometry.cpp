#include "robot_agent/odometry.hpp"

#include <algorithm>

namespace roomwise::agent {

std::vector<Odometry> split_by_task(const Odometry& trip, const std::vector<Odometry>& at_goal,
                                    std::size_t task_count) {
    std::vector<Odometry> out(task_count);
    if (task_count == 0) return out;
    const std::size_t reached = std::min(at_goal.size(), task_count);
    Odometry previous;
    for (std::size_t i = 0; i < reached; ++i) {
        out[i] = at_goal[i] - previous;
        previous = at_goal[i];
    }
    const Odometry rest = trip - previous;
    out[reached < task_count ? reached : task_count - 1] += rest;
    return out;
}

}  // namespace roomwise::agent
