#pragma once

#include <cstddef>
#include <mutex>
#include <optional>
#include <span>
#include <unordered_map>

#include "allocator/decision.hpp"
#include "domain/task.hpp"
#include "domain/time.hpp"

namespace roomwise::services {

/// A task's latest plan and when the decision that made it was taken.
struct PostedPlan {
    allocator::TaskPlan plan;
    domain::Timestamp planned_at{};
};

/// The dispatcher's latest plan per pending task (issue 18: "tasks show it"), for GetTask,
/// ListTasks and the dashboard: each decision of the expected policy plans every task of every
/// chain it costed (planned start, ETA, success probability, deferred or not), and a task's
/// newest plan replaces its older one. Derived state: per server (each server sees only its own
/// decisions), in memory, never persisted; a restart starts empty and the next decisions fill
/// it. A plan is only shown while its task is pending. Thread-safe.
class PlanBoard final {
public:
    /// Posts one decision's plans, taken at `now` over a snapshot whose pending execute tasks
    /// are `pending`: each plan replaces its task's previous one, and the plans of tasks that
    /// are no longer in `pending` (claimed, canceled, done) are dropped.
    void post(domain::Timestamp now, std::span<const allocator::TaskPlan> plans,
              std::span<const domain::Task> pending);
    /// Drops the plans of tasks that just left pending (a claim handed them out).
    void forget(std::span<const domain::TaskId> ids);

    /// The task's latest plan while it is pending; nullopt when it is not pending or no
    /// decision planned it.
    [[nodiscard]] std::optional<PostedPlan> plan_for(const domain::Task& task) const;
    /// How many tasks have a plan.
    [[nodiscard]] std::size_t size() const;

private:
    mutable std::mutex mu_;
    std::unordered_map<domain::TaskId, PostedPlan> plans_;
};

}  // namespace roomwise::services
