#pragma once

// The agent's task values <-> the roomwise.v1 contract; shared by roomwise-agent and the
// VDA 5050 bridge, which both speak RobotLink.

#include <cstdint>
#include <string>
#include <vector>

#include "robot_agent/task.hpp"
#include "roomwise/v1/robot_link.pb.h"

namespace roomwise::agent {

/// An unknown or unspecified type is an execute task.
[[nodiscard]] TaskKind kind_from_proto(roomwise::v1::TaskType t);
[[nodiscard]] roomwise::v1::TaskType kind_to_proto(TaskKind k);

/// The TaskGoal as an assignment: goals, path, token, station, door; charge_to 0 means 100 %;
/// without task_ids, the goals' task ids.
[[nodiscard]] TaskAssignment from_proto(const roomwise::v1::TaskGoal& g);

/// "[1,2,3]", for logs (the fault tests read it from the agents' logs).
[[nodiscard]] std::string ids_text(const std::vector<int64_t>& ids);

}  // namespace roomwise::agent
