#pragma once

#include <cstddef>
#include <optional>
#include <unordered_map>

#include "allocator/chains.hpp"
#include "allocator/ranking.hpp"
#include "allocator/task_kind.hpp"

namespace roomwise::allocator {

/// Large execute tasks (thesis 3.3.1, eq. 3.2): the eligible chains of pending execute tasks,
/// costed with their door possibilities at arrival, offered below execute.threshold when the
/// whole trip and the way to a station keep the battery reserve.
class ExecuteKind final : public TaskKind {
public:
    [[nodiscard]] DecisionKind decision_kind() const override { return DecisionKind::kExecute; }
    void collect(const DecisionContext& ctx, Decision& d,
                 std::vector<domain::Point2>& targets) override;
    bool offer(const DecisionContext& ctx, std::span<const std::optional<domain::TravelCost>> legs,
               const std::string& why_not_before, Decision& d, std::string& why_not) override;
    [[nodiscard]] std::optional<domain::Timestamp> next_start() const override {
        return chains_.next_earliest_start;
    }

private:
    /// Product of the open possibilities of the doors the leg from -> to passes, each looked
    /// up when the robot is expected there (departure `depart_s` after now).
    [[nodiscard]] double leg_possibility(const DecisionContext& ctx, domain::Point2 from,
                                         domain::Point2 to, double depart_s,
                                         double duration_s) const;
    /// Chain `c`'s inputs and cost with first leg `first`; nullopt when a later leg is
    /// unreachable.
    [[nodiscard]] std::optional<Scored> score(const DecisionContext& ctx, std::size_t c,
                                              const domain::TravelCost& first,
                                              DecisionStats& stats) const;

    ChainSet chains_;
    std::unordered_map<domain::DoorId, domain::Point2> door_at_;
};

}  // namespace roomwise::allocator
