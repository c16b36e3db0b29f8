#include "services/plan_board.hpp"

#include <unordered_set>

namespace roomwise::services {

void PlanBoard::post(domain::Timestamp now, std::span<const allocator::TaskPlan> plans,
                     std::span<const domain::Task> pending) {
    std::lock_guard lock(mu_);
    if (plans.empty() && plans_.empty()) return;  // the thesis policy plans nothing
    for (const auto& p : plans) plans_[p.task_id] = PostedPlan{p, now};
    // Bounded by the pending tasks: a task that left pending loses its plan at the next post.
    std::unordered_set<domain::TaskId> still;
    still.reserve(pending.size());
    for (const auto& t : pending) still.insert(t.id);
    std::erase_if(plans_, [&](const auto& kv) { return !still.contains(kv.first); });
}

void PlanBoard::forget(std::span<const domain::TaskId> ids) {
    std::lock_guard lock(mu_);
    for (auto id : ids) plans_.erase(id);
}

std::optional<PostedPlan> PlanBoard::plan_for(const domain::Task& task) const {
    // A snapshot a little older than a claim may still post the claimed task's plan: shown
    // only while the task is pending, and dropped at the next post.
    if (task.status != domain::TaskStatus::kPending) return std::nullopt;
    std::lock_guard lock(mu_);
    const auto it = plans_.find(task.id);
    if (it == plans_.end()) return std::nullopt;
    return it->second;
}

std::size_t PlanBoard::size() const {
    std::lock_guard lock(mu_);
    return plans_.size();
}

}  // namespace roomwise::services
