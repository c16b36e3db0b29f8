#pragma once

#include <cstddef>
#include <vector>

#include "allocator/ranking.hpp"
#include "allocator/task_kind.hpp"

namespace roomwise::allocator {

/// Gather environment information (thesis eq. 3.3): a trip to one door, offered when gathering
/// is enabled, to doors not measured moments ago and (by AllocatorConfig) not used by another
/// robot.
class GatherKind final : public TaskKind {
public:
    [[nodiscard]] DecisionKind decision_kind() const override { return DecisionKind::kGather; }
    void collect(const DecisionContext& ctx, Decision& d,
                 std::vector<domain::Point2>& targets) override;
    bool offer(const DecisionContext& ctx, std::span<const std::optional<domain::TravelCost>> legs,
               const std::string& why_not_before, Decision& d, std::string& why_not) override;

private:
    [[nodiscard]] Scored score(const DecisionContext& ctx, std::size_t j,
                               const domain::TravelCost& leg) const;

    std::vector<std::size_t> candidates_;  ///< indices into snapshot.doors
};

}  // namespace roomwise::allocator
