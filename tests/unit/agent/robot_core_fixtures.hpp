#pragma once
// Shared by the agent's unit tests: a robot configuration, an execute task and a stepping loop.

#include <chrono>
#include <optional>
#include <vector>

#include "robot_agent/robot_core.hpp"
#include "domain/time.hpp"

namespace roomwise::agent::testing {

// 2020-06-01 09:00:00 UTC, a Monday, as in the thesis's tables.
inline const domain::Timestamp kT0 =
    std::chrono::sys_days{std::chrono::year{2020} / 6 / 1} + std::chrono::hours{9};

inline RobotConfig config() {
    RobotConfig c;
    c.motion = {0.5, 1.0};
    c.battery = {0.05, 0.02};
    return c;
}

inline TaskAssignment execute(std::vector<TaskGoalPoint> goals,
                              std::vector<domain::Point2> path = {}) {
    TaskAssignment t;
    t.kind = TaskKind::kExecute;
    for (const auto& g : goals) t.task_ids.push_back(g.task_id);
    t.goals = std::move(goals);
    t.path = std::move(path);
    t.attempt_token = 77;
    return t;
}

// Run the core in 50 ms steps for up to `seconds`, stopping at an outcome.
inline std::optional<TaskOutcome> run(RobotCore& core, domain::Timestamp& now, double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * 20); ++i) {
        now = domain::add(now, domain::Seconds{0.05});
        core.step(domain::Seconds{0.05}, now);
        if (auto o = core.take_outcome()) return o;
    }
    return std::nullopt;
}

}  // namespace roomwise::agent::testing
