#include "prediction/concentration_estimate.hpp"

#include <algorithm>

namespace roomwise::prediction {

std::optional<double> estimate_concentration(const std::vector<std::vector<UnitCounts>>& slots,
                                             double min_k, double max_k) {
    double scatter = 0.0;    // S
    double chance = 0.0;     // the part of E[S] that does not depend on K
    double per_share = 0.0;  // the coefficient of 1 / (K + 1)
    for (const auto& units : slots) {
        double opened = 0.0, total = 0.0;
        int with_data = 0;
        for (const auto& u : units) {
            if (u.total <= 0.0) continue;
            opened += u.opened;
            total += u.total;
            ++with_data;
        }
        if (with_data < 2) continue;
        const double pbar = opened / total;
        const double var = pbar * (1.0 - pbar);
        if (var <= 0.0) continue;  // every unit always open (or closed): no information on K
        chance += var * (with_data - 1);
        for (const auto& u : units) {
            if (u.total <= 0.0) continue;
            const double p = u.opened / u.total;
            scatter += u.total * (p - pbar) * (p - pbar);
            per_share += var * std::max(0.0, u.total - 1.0) * (1.0 - u.total / total);
        }
    }
    if (per_share <= 0.0) return std::nullopt;
    const double excess = scatter - chance;
    if (excess <= 0.0) return max_k;
    // excess = per_share / (K + 1)
    return std::clamp(per_share / excess - 1.0, min_k, max_k);
}

}  // namespace roomwise::prediction
