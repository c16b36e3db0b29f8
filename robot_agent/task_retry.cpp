#include "robot_agent/task_retry.hpp"

#include <algorithm>

namespace roomwise::agent {

domain::Timestamp task_retry_at(const domain::Clock& server_clock, double retry_after_s,
                                TaskRetryLimits limits) {
    const auto lo = server_clock.simulated_of_wall(limits.min_wall);
    const auto hi = server_clock.simulated_of_wall(limits.max_wall);
    const auto wait = std::clamp(domain::Seconds(retry_after_s), lo, hi);
    return server_clock.now() + std::chrono::duration_cast<domain::Duration>(wait);
}

}  // namespace roomwise::agent
