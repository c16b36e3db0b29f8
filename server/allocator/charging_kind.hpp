#pragma once

#include <optional>
#include <span>
#include <string>

#include "allocator/task_kind.hpp"

namespace roomwise::allocator {

/// Charging (thesis eq. 3.4): the cheapest reachable station. Decided first when the battery
/// is below the charging threshold and, as the fallback, when only the reserve blocked every
/// other offer. Unlike the other kinds it prices its stations with exact legs (few stations).
class ChargingKind final : public TaskKind {
public:
    [[nodiscard]] DecisionKind decision_kind() const override { return DecisionKind::kCharging; }
    /// Charging takes no part in the shared coarse batch.
    void collect(const DecisionContext&, Decision&, std::vector<domain::Point2>&) override {}
    /// Prices every station from the robot (one exact batch) and offers the cheapest ones;
    /// `legs` is ignored. Without a reachable station it returns false.
    bool offer(const DecisionContext& ctx, std::span<const std::optional<domain::TravelCost>> legs,
               const std::string& why_not_before, Decision& d, std::string& why_not) override;
};

}  // namespace roomwise::allocator
