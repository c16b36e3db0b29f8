#pragma once

#include <span>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "domain/geometry.hpp"

namespace roomwise::services {

/// What the services ask of path planning beyond travel costs (those are
/// domain::TravelCostEstimator): full trajectories for what was handed out, and reachability of
/// a user's target. planner::Planner (OMPL behind a pimpl) implements it; tests use a fake.
/// All members are safe to call concurrently.
class PathPlanner {
public:
    virtual ~PathPlanner() = default;

    /// A trajectory from `from` through `goals`, one leg per goal; each leg starts with the
    /// previous heading. INVALID_ARGUMENT for a point off the map or not free for the robot,
    /// NOT_FOUND when no path exists.
    [[nodiscard]] virtual absl::StatusOr<std::vector<domain::Trajectory>> plan_chain(
        domain::Pose2 from, std::span<const domain::Point2> goals) const = 0;

    /// OK when a robot at `from` can reach `to`; INVALID_ARGUMENT / NOT_FOUND naming the point.
    [[nodiscard]] virtual absl::Status check_reachable(domain::Point2 from,
                                                       domain::Point2 to) const = 0;
};

}  // namespace roomwise::services
