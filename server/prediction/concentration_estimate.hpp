#pragma once

#include <optional>
#include <vector>

namespace roomwise::prediction {

/// Counts of one unit (a door of a group, or a weekday of a door) in one slot.
struct UnitCounts {
    double opened = 0.0;
    double total = 0.0;
};

/// Empirical Bayes for partial pooling: how strongly units (doors of a group, weekdays of a
/// door) should be shrunk towards their pool, from how much they actually differ.
///
/// Model: in slot s, unit i's open probability is drawn from a Beta with mean pbar_s and
/// concentration K (the prior's weight in pseudo-measurements); its counts are binomial.
/// Method of moments over all slots: the observed between-unit scatter
///     S = sum_s sum_i n_is (p_is - pbar_s)^2
/// has expectation sum_s pbar_s (1 - pbar_s) [ (m_s - 1) + sum_i (n_is - 1)(1 - n_is / N_s) / (K +
/// 1) ] (m_s units with data, N_s their total), which is solved for K. `slots[s]` lists the units
/// of slot s. Returns nullopt when nothing can be estimated (fewer than two units with data in
/// every slot, or no repeated measurements); K is clamped to [min_k, max_k], and units that do
/// not differ beyond chance give max_k.
[[nodiscard]] std::optional<double> estimate_concentration(
    const std::vector<std::vector<UnitCounts>>& slots, double min_k, double max_k);

}  // namespace roomwise::prediction
