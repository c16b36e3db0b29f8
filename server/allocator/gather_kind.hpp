#pragma once

#include <cstddef>
#include <unordered_map>
#include <vector>

#include "allocator/ranking.hpp"
#include "allocator/task_kind.hpp"

namespace roomwise::allocator {

/// Gather environment information (thesis eq. 3.3): a trip to one door, offered when gathering
/// is enabled, to doors not measured moments ago and (by AllocatorConfig) not used by another
/// robot. Under the expected policy a gather is valued first by the tasks it may release
/// (`held_back`: pending tasks deferred behind the door, weighted by the door's open
/// probability at arrival; docs/cost-model.md, "Gather by value"), then by eq. 3.3.
class GatherKind final : public TaskKind {
public:
    /// `held_back` (may be null): filled before offer() is called (ExecuteKind::held_back).
    explicit GatherKind(const std::unordered_map<domain::DoorId, int>* held_back = nullptr)
        : held_back_(held_back) {}

    [[nodiscard]] DecisionKind decision_kind() const override { return DecisionKind::kGather; }
    void collect(const DecisionContext& ctx, Decision& d,
                 std::vector<domain::Point2>& targets) override;
    bool offer(const DecisionContext& ctx, std::span<const std::optional<domain::TravelCost>> legs,
               const std::string& why_not_before, Decision& d, std::string& why_not) override;

private:
    [[nodiscard]] Scored score(const DecisionContext& ctx, std::size_t j,
                               const domain::TravelCost& leg) const;

    std::vector<std::size_t> candidates_;  ///< indices into snapshot.doors
    const std::unordered_map<domain::DoorId, int>* held_back_;
};

}  // namespace roomwise::allocator
