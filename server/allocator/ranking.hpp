#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "allocator/decision.hpp"
#include "domain/geometry.hpp"
#include "domain/time.hpp"
#include "domain/travel_cost_estimator.hpp"

namespace roomwise::allocator {

/// A costed candidate of any kind before it becomes an Offer; cheap to sort.
struct Scored {
    std::size_t index = 0;  ///< the kind's own candidate index (chain, door or station)
    double cost = 0.0;
    domain::TaskId tie = 0;  ///< deterministic tie-break (first task / door / station id)
    CostTerms terms;
    CostInputs inputs;
};

/// Sorts by cost, then by the tie-break id.
inline void rank(std::span<Scored> v) {
    std::sort(v.begin(), v.end(), [](const Scored& a, const Scored& b) {
        if (a.cost != b.cost) return a.cost < b.cost;
        return a.tie < b.tie;
    });
}

/// Adds an offer in rank order: the first becomes the decision's offer, later ones runner-ups.
inline void add_offer(Decision& d, Offer o) {
    if (!d.offer) {
        d.offer = std::move(o);
    } else {
        d.alternatives.push_back(std::move(o));
    }
}

/// Offers the decision holds so far (the chosen one and its runner-ups).
inline std::size_t offer_count(const Decision& d) {
    return d.alternatives.size() + (d.offer ? 1 : 0);
}

/// `now` plus `seconds`.
inline domain::Timestamp after(domain::Timestamp now, double seconds) {
    return now + std::chrono::duration_cast<domain::Duration>(domain::Seconds(seconds));
}

/// Re-costs the first `k` of `ranked` (sorted by coarse cost) with exact legs from `from`, one
/// batch, and ranks them again. `target_of(sc)` is a candidate's first goal; `rescore(sc, leg)`
/// its new score, or nullopt to drop it (rescore counts why; a candidate whose exact leg is
/// missing is counted as unreachable here). Exact costs are not above
/// coarse ones, so the refined candidates stay ahead of the rest.
template <class TargetOf, class Rescore>
void refine_best(std::vector<Scored>& ranked, std::size_t k,
                 const domain::TravelCostEstimator& est, domain::Point2 from, TargetOf target_of,
                 Rescore rescore, DecisionStats& stats) {
    k = std::min(k, ranked.size());
    if (k == 0) return;
    std::vector<domain::Point2> targets;
    targets.reserve(k);
    for (std::size_t i = 0; i < k; ++i) targets.push_back(target_of(ranked[i]));
    ++stats.estimator_batch_calls;
    const auto exact = est.estimate_many(from, targets);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < k; ++i) {
        if (!exact[i]) {
            ++stats.unreachable;
            continue;
        }
        const std::optional<Scored> sc = rescore(ranked[i], *exact[i]);
        if (!sc) continue;
        ranked[kept++] = *sc;
    }
    ranked.erase(ranked.begin() + static_cast<std::ptrdiff_t>(kept),
                 ranked.begin() + static_cast<std::ptrdiff_t>(k));
    rank(std::span(ranked).first(kept));
}

}  // namespace roomwise::allocator
