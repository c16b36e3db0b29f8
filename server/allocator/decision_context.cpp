#include "allocator/decision_context.hpp"

#include <algorithm>
#include <chrono>

#include "allocator/allocator.hpp"
#include "allocator/ranking.hpp"

namespace roomwise::allocator {

domain::Duration arrival_half_width(const AllocatorConfig& config, double eta_s) {
    const double half_s =
        std::max(config.arrival_window_min_s, config.arrival_window_fraction * eta_s);
    return std::chrono::duration_cast<domain::Duration>(std::chrono::duration<double>(half_s));
}

domain::Duration DecisionContext::arrival_half_width(double eta_s) const {
    return allocator::arrival_half_width(config, eta_s);
}

double DecisionContext::arrival_possibility(domain::DoorId door, double eta_s) const {
    return lookup.possibility_around(door, after(now, eta_s), arrival_half_width(eta_s));
}

std::optional<double> DecisionContext::reserve_after(domain::Point2 last, double trip_pct,
                                                     DecisionStats& stats) const {
    if (stations.empty()) return battery_pct - trip_pct;
    // `last` is a task's goal or a door: a static point, so single-trip queries, which the real
    // estimator caches per pair, make the reserve check free after a task's first decision.
    std::optional<double> best;
    for (const auto& station : stations) {
        ++stats.estimator_single_calls;
        const auto c = estimator.estimate(last, station);
        if (c && (!best || c->battery_pct < *best)) best = c->battery_pct;
    }
    if (!best) return std::nullopt;
    return battery_pct - trip_pct - *best;
}

}  // namespace roomwise::allocator
