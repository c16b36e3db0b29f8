#pragma once

#include "domain/geometry.hpp"
#include "domain/task.hpp"
#include "domain/time.hpp"

namespace roomwise::domain {

/// When and where another robot of the fleet will next be free to take a task: an idle robot
/// where it stands, at its next request; a busy one at the last goal of what it holds, at its
/// expected arrival there. What the expected policy's fleet assignment plans the requesting
/// robot's choice against (docs/cost-model.md, "Fleet-level assignment").
struct RobotAvailability {
    RobotId robot_id;
    Point2 position;
    Timestamp free_at{};
};

}  // namespace roomwise::domain
