#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "allocator/decision.hpp"
#include "allocator/decision_context.hpp"
#include "domain/geometry.hpp"
#include "domain/travel_cost_estimator.hpp"

namespace roomwise::allocator {

/// One kind of work the allocator can offer (execute, gather, charging, ...), in the spirit of
/// rmf_task's Task::Model: the kind knows its candidates, their cost and their reserve check;
/// Allocator::decide only loops over kinds in priority order (docs/cost-model.md, "Task
/// kinds"). The claim of an offer is the services' side of the same kind
/// (services/offer_claim.hpp). A kind object lives for one decision (it keeps the candidates
/// between collect and offer), so decide() stays const and thread-safe.
class TaskKind {
public:
    virtual ~TaskKind() = default;

    /// What a decision for this kind's offer is.
    [[nodiscard]] virtual DecisionKind decision_kind() const = 0;

    /// Finds this kind's candidates and appends the first goal of each to `targets`: the
    /// allocator prices them all in one coarse batch from the robot. Counts exclusions in
    /// `d.stats`.
    virtual void collect(const DecisionContext& ctx, Decision& d,
                         std::vector<domain::Point2>& targets) = 0;

    /// Costs the candidates (their coarse first legs in `legs`, in collect order), re-costs
    /// the best exactly, checks the battery reserve lazily and adds up to ctx.wanted offers to
    /// `d` (best first). True if it added one; then it also set `d.reason` (prefixed by
    /// `why_not_before`, what the kinds before it said). Otherwise returns false and leaves
    /// in `why_not` why it offered nothing.
    virtual bool offer(const DecisionContext& ctx, std::span<const std::optional<domain::TravelCost>> legs,
                       const std::string& why_not_before, Decision& d, std::string& why_not) = 0;

    /// When a candidate not yet startable becomes startable (for an idle robot's retry hint).
    [[nodiscard]] virtual std::optional<domain::Timestamp> next_start() const {
        return std::nullopt;
    }
};

}  // namespace roomwise::allocator
