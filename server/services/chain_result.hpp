#pragma once

#include <string>
#include <string_view>

#include "services/ports/task_store.hpp"

namespace roomwise::services {

/// What one task of a robot's result (thesis table 4.5) is recorded as.
struct ChainTaskOutcome {
    TaskOutcome outcome = TaskOutcome::kSucceeded;
    std::string reason;
};

/// The outcome of the `index`-th task (0-based) of an assignment whose result says
/// `succeeded` with `description` after `goals_reached` goals: a task whose goal was reached
/// before the chain failed succeeded; after a cancel the tasks still held go back to the queue
/// ("not attempted: ..."); the tasks after the failing goal are "not attempted: an earlier goal
/// failed (...)". The one rule: services::RobotSessions (the server's robot streams) and
/// roomwise-whatif record results with it.
[[nodiscard]] ChainTaskOutcome chain_task_outcome(bool succeeded, std::string_view description,
                                                  int goals_reached, int index);

}  // namespace roomwise::services
