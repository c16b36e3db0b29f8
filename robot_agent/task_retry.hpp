#pragma once

#include <chrono>

#include "domain/clock.hpp"

namespace roomwise::agent {

/// Bounds on how long a robot waits before asking for a task again, in wall time.
struct TaskRetryLimits {
    std::chrono::milliseconds min_wall{200};  ///< a zero retry would flood the server
    std::chrono::seconds max_wall{3600};      ///< a bogus huge retry would park the robot
};

/// When (on `server_clock`, the server's possibly simulated time) to ask for a task again after
/// a NoTask that says "retry after `retry_after_s` seconds" (server seconds). The retry is kept
/// in server time and compared with server_clock.now(), so nobody divides by the clock speed;
/// the wall bounds go through Clock::simulated_of_wall.
[[nodiscard]] domain::Timestamp task_retry_at(const domain::Clock& server_clock, double retry_after_s,
                                              TaskRetryLimits limits = {});

}  // namespace roomwise::agent
