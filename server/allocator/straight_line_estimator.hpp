#pragma once

#include <optional>
#include <span>
#include <vector>

#include "domain/geometry.hpp"
#include "domain/travel_cost_estimator.hpp"

namespace roomwise::allocator {

/// Settings of StraightLineEstimator.
struct StraightLineEstimatorConfig {
    double speed_mps = 0.5;          ///< > 0
    double battery_pct_per_m = 0.1;  ///< eq. 3.1's W_position in percent per metre
};

/// A TravelCostEstimator that ignores obstacles: straight line, no rotation. A lower bound of
/// the real planner's costs; for tests, benchmarks and as a planner-less fallback.
class StraightLineEstimator final : public domain::TravelCostEstimator {
public:
    explicit StraightLineEstimator(StraightLineEstimatorConfig config = {}) : config_(config) {}

    [[nodiscard]] std::vector<std::optional<domain::TravelCost>> estimate_many(
        domain::Point2 from, std::span<const domain::Point2> targets) const override {
        std::vector<std::optional<domain::TravelCost>> out;
        out.reserve(targets.size());
        for (const auto& t : targets) out.push_back(cost(from, t));
        return out;
    }
    [[nodiscard]] std::optional<domain::TravelCost> estimate(domain::Point2 from,
                                                             domain::Point2 to) const override {
        return cost(from, to);
    }

private:
    [[nodiscard]] domain::TravelCost cost(domain::Point2 from, domain::Point2 to) const {
        const double d = domain::distance_m(from, to);
        return domain::TravelCost{d, 0.0, d * config_.battery_pct_per_m, d / config_.speed_mps};
    }
    StraightLineEstimatorConfig config_;
};

}  // namespace roomwise::allocator
