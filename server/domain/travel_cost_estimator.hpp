#pragma once

#include <optional>
#include <span>
#include <vector>

#include "domain/geometry.hpp"

namespace roomwise::domain {

/// What a trip costs, as the allocator needs it.
struct TravelCost {
    double length_m = 0.0;      ///< path length
    double rotation_rad = 0.0;  ///< sum of heading changes along the path
    double battery_pct = 0.0;   ///< thesis eq. 3.1 with the server's consumption weights, percent
    double duration_s = 0.0;    ///< expected travel time at the configured speed and turn rate
};

/// Estimates trip costs. The allocator's only view of the planner: no OMPL types.
class TravelCostEstimator {
public:
    virtual ~TravelCostEstimator() = default;

    /// Costs from `from` to every target, in order; nullopt where a target is unreachable.
    /// Implementations answer all targets with one search from `from`.
    [[nodiscard]] virtual std::vector<std::optional<TravelCost>> estimate_many(
        Point2 from, std::span<const Point2> targets) const = 0;

    /// Quicker costs for ranking many targets: the same reachability as estimate_many and, per
    /// target, a cost that is (up to rounding) never below estimate_many's. The allocator ranks
    /// with these and re-costs only its best candidates with estimate_many. Default: exact.
    [[nodiscard]] virtual std::vector<std::optional<TravelCost>> estimate_many_coarse(
        Point2 from, std::span<const Point2> targets) const {
        return estimate_many(from, targets);
    }

    /// Cost of one trip; nullopt when unreachable.
    [[nodiscard]] virtual std::optional<TravelCost> estimate(Point2 from, Point2 to) const {
        const Point2 t[1] = {to};
        return estimate_many(from, t).front();
    }
};

}  // namespace roomwise::domain
