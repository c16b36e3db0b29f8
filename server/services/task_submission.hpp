#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "domain/clock.hpp"
#include "domain/task.hpp"
#include "services/ports/path_planner.hpp"
#include "services/ports/task_store.hpp"
#include "world/world.hpp"

namespace roomwise::services {

/// A user's execute task as submitted (thesis table 3.1).
struct ExecuteRequest {
    domain::Point2 target;
    int priority = 0;
    std::optional<domain::Timestamp> earliest_start;
    std::optional<domain::TaskId> dependency;
    std::string description;
    /// Finish by then if at all possible; not in the past, not before earliest_start.
    std::optional<domain::Timestamp> deadline;
};

/// Validates and stores users' execute tasks and chains: priority 2..4, description at most
/// kMaxDescriptionBytes without NUL bytes, every point finite, on the map, free and reachable.
/// A deadline must not be in the past (by the injected clock) nor before earliest_start.
/// Every rejection is INVALID_ARGUMENT (or NOT_FOUND for a missing dependency) with the offending
/// value in the message; a chain with one bad point stores none.
class TaskSubmission {
public:
    static constexpr std::size_t kMaxDescriptionBytes = 4096;
    static constexpr std::size_t kMaxChainLength = 100;

    TaskSubmission(TaskStore& tasks, const world::World& world, const PathPlanner& planner,
                   const domain::Clock& clock);

    absl::StatusOr<domain::Task> submit(const ExecuteRequest& request);
    absl::StatusOr<std::vector<domain::Task>> submit_chain(std::span<const domain::Point2> points,
                                                           int priority,
                                                           std::optional<domain::Timestamp> earliest_start,
                                                           const std::string& description,
                                                           std::optional<domain::Timestamp> deadline =
                                                               std::nullopt);

    /// Checks one target point: finite, on the map, in a free cell, reachable from the corridor.
    [[nodiscard]] absl::Status validate_point(domain::Point2 p, const std::string& field) const;

private:
    [[nodiscard]] absl::Status validate_common(int priority, const std::string& description) const;
    [[nodiscard]] absl::Status validate_deadline(std::optional<domain::Timestamp> deadline,
                                                 std::optional<domain::Timestamp> earliest_start,
                                                 domain::Timestamp now) const;

    TaskStore& tasks_;
    const world::World& world_;
    const PathPlanner& planner_;
    const domain::Clock& clock_;
    domain::Point2 reference_;  ///< a corridor point every target must be reachable from
};

}  // namespace roomwise::services
